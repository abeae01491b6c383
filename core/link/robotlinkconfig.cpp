// RobotLink: the robot model on the wire — CONFIG at connection, and again whenever the
// model changes, as soon as the firmware is idle (it refuses CONFIG while it moves).

#include "link/robotlink.h"
#include "link/wireconfig.h"

#include <utility>

namespace spoonbot::link {

namespace {

constexpr std::uint8_t kAllJoints = (1u << kJointCount) - 1;

} // namespace

bool RobotLink::acceptModel(const RobotModel &model)
{
    for (int j = 0; j < kJointCount; ++j) {
        const auto config = toJointConfig(model, j);
        if (!config) {
            fail(LinkErrorKind::ConfigRejected, QString::fromStdString(config.error().message));
            return false;
        }
    }
    m_model = model;
    return true;
}

void RobotLink::setModel(const RobotModel &model)
{
    if (!acceptModel(model))
        return;
    // Before HELLO the handshake sends the new model anyway.
    m_configPending = m_helloSeen;
    reconfigureIfPending();
}

void RobotLink::reconfigureIfPending()
{
    if (!m_configPending || m_state != LinkState::Ready)
        return;
    m_configPending = false;
    m_reconfiguring = true;
    m_configAckedMask = 0;
    setState(LinkState::Connecting);
    for (int j = 0; j < kJointCount; ++j)
        sendConfig(j, 1);
}

void RobotLink::sendConfig(int joint, int attempt)
{
    proto::Config config;
    config.joint = static_cast<std::uint8_t>(joint);
    config.config = *toJointConfig(m_model, joint); // checked by acceptModel
    std::uint8_t body[proto::kMaxBodyBytes];
    const std::uint8_t length = config.pack(body);
    InFlightFrame record;
    record.joint = config.joint;
    record.attempt = attempt;
    sendFrame(proto::MsgType::Config, body, length, record);
}

void RobotLink::onConfigAck(const proto::Frame &frame)
{
    proto::ConfigAck ack;
    if (!ack.unpack(frame.body, frame.bodyLength))
        return;
    std::vector<InFlightFrame> lost;
    m_window.answer(frame.seq, lost);
    for (const InFlightFrame &f : lost)
        onLost(f);
    if (ack.joint >= kJointCount || m_state != LinkState::Connecting)
        return;
    m_configAckedMask = static_cast<std::uint8_t>(m_configAckedMask | (1u << ack.joint));
    if (m_configAckedMask != kAllJoints)
        return;
    setState(LinkState::Ready);
    if (std::exchange(m_reconfiguring, false))
        emit reconfigured();
    else
        emit connected(m_info);
}

} // namespace spoonbot::link
