#include "session/appcontext.h"

#include "sim/transportfactory.h"

namespace spoonbot::session {

AppContext::AppContext(link::TransportFactory factory, QString profileDirectory, QObject *parent)
    : QObject(parent)
    , m_link(factory ? std::move(factory) : sim::defaultTransportFactory(m_config.source()))
    , m_profiles(std::move(profileDirectory))
    , m_session(m_link, m_config.model())
    , m_meals(m_session, m_link, m_profiles.directory() + QStringLiteral("/meals"))
    , m_recorder(m_link)
{
    connect(&m_config, &RobotConfigStore::modelChanged, this, [this] {
        m_session.setModel(m_config.model());
        m_link.setModel(m_config.model());
    });
}

void AppContext::connectTo(const QString &portName)
{
    if (m_link.state() != link::LinkState::Disconnected)
        m_link.disconnectFrom();
    m_link.connectTo(portName, m_config.model());
}

} // namespace spoonbot::session
