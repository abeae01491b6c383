#include "sim/virtualtransport.h"

#include "sim/simulatedrobot.h"

namespace spoonbot::sim {

VirtualTransport::VirtualTransport(std::shared_ptr<SimulatedRobot> robot, QObject *parent)
    : link::Transport(parent), m_robot(std::move(robot))
{
}

VirtualTransport::~VirtualTransport()
{
    close();
}

bool VirtualTransport::open(link::TransportFailure &, QString &)
{
    close();
    m_fromRobot = connect(m_robot.get(), &SimulatedRobot::bytesToHost, this, &link::Transport::bytesReceived,
                          Qt::QueuedConnection);
    m_robot->powerOn();
    m_open = true;
    return true;
}

void VirtualTransport::close()
{
    disconnect(m_fromRobot);
    m_open = false;
}

void VirtualTransport::write(const QByteArray &bytes)
{
    if (!m_open)
        return;
    QMetaObject::invokeMethod(
        m_robot.get(), [robot = m_robot, bytes] { robot->receiveFromHost(bytes); }, Qt::QueuedConnection);
}

} // namespace spoonbot::sim
