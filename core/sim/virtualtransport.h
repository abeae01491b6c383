#pragma once
// The in-process port to a SimulatedRobot. Opening it resets the robot's board, as opening
// a Mega's port does; bytes travel both ways through queued calls, so neither side ever
// re-enters the other.

#include "link/transport.h"

#include <QPointer>

#include <memory>

namespace spoonbot::sim {

class SimulatedRobot;

class VirtualTransport : public link::Transport
{
    Q_OBJECT
public:
    explicit VirtualTransport(std::shared_ptr<SimulatedRobot> robot, QObject *parent = nullptr);
    ~VirtualTransport() override;

    bool open(link::TransportFailure &failure, QString &message) override;
    void close() override;
    bool isOpen() const override { return m_open; }
    void write(const QByteArray &bytes) override;

private:
    std::shared_ptr<SimulatedRobot> m_robot;
    QMetaObject::Connection m_fromRobot;
    bool m_open = false;
};

} // namespace spoonbot::sim
