#include "link/handshake.h"

#include "link/linkconstants.h"
#include "link/wireconfig.h"
#include "protocol/messages.h"

#include <utility>

namespace spoonbot::link {

namespace {

constexpr std::uint8_t kAllJoints = (1u << kJointCount) - 1;

} // namespace

VoidResult Handshake::acceptModel(const RobotModel &model)
{
    for (int j = 0; j < kJointCount; ++j) {
        const auto config = toJointConfig(model, j);
        if (!config)
            return config.error();
    }
    m_model = model;
    // Before HELLO the handshake sends the new model anyway.
    m_configPending = m_helloSeen;
    return Done{};
}

void Handshake::begin(const QString &portName, const QString &displayName, qint64 openedMs)
{
    m_info = LinkInfo{};
    m_info.portName = portName;
    m_info.displayName = displayName;
    m_openedMs = openedMs;
    m_helloRequests = 0;
    m_helloSeen = false;
    m_held = false;
    m_configAckedMask = 0;
    m_configPending = m_reconfiguring = false;
}

Handshake::Hello Handshake::onHello(const proto::Frame &frame, std::vector<InFlightFrame> &lost)
{
    proto::Hello hello;
    if (!hello.unpack(frame.body, frame.bodyLength))
        return Hello::Ignored;
    const auto request = m_channel.answer(frame.seq, lost);
    const bool answersRequest = request && request->type == proto::MsgType::HelloRequest;
    if (m_helloSeen && answersRequest)
        return Hello::Ignored;
    const bool restarted = m_helloSeen;
    if (hello.protocolVersion != proto::kProtocolVersion || hello.jointCount != proto::kJointCount) {
        m_message = QStringLiteral("the firmware on %1 speaks protocol %2 for %3 joints; this spoonbot needs "
                                   "protocol %4 for %5 joints: flash the firmware of this release")
                        .arg(m_info.displayName)
                        .arg(hello.protocolVersion)
                        .arg(hello.jointCount)
                        .arg(proto::kProtocolVersion)
                        .arg(proto::kJointCount);
        return Hello::Mismatch;
    }
    m_helloSeen = true;
    m_info.firmwareVersion = QStringLiteral("%1.%2.%3")
                                 .arg(hello.firmwareMajor)
                                 .arg(hello.firmwareMinor)
                                 .arg(hello.firmwarePatch);
    m_info.bufferSetpoints = hello.bufferSetpoints;
    m_info.bufferBytes = hello.bufferBytes;
    m_info.servoPeriodMs = hello.servoPeriodMs;
    m_info.hostTimeoutMs = hello.hostTimeoutMs;
    m_info.maxSetpointsPerFrame = hello.maxSetpointsPerFrame;
    m_channel.window().setWindowBytes(static_cast<std::uint16_t>(hello.bufferBytes));
    m_channel.window().setFreeSetpoints(0); // known from the first reply
    m_configPending = m_reconfiguring = false; // this handshake sends the current model
    sendHandshake();
    return restarted ? Hello::Restarted : Hello::Configuring;
}

void Handshake::sendHandshake()
{
    m_channel.sendCommand(proto::MsgType::Stop);
    m_channel.sendCommand(proto::MsgType::Clear);
    sendAllConfigs();
}

void Handshake::retryAfterHold()
{
    m_held = false;
    sendHandshake();
}

bool Handshake::waitForHello(qint64 nowMs)
{
    if (m_helloSeen)
        return true;
    const qint64 sinceOpenMs = nowMs - m_openedMs;
    if (sinceOpenMs >= kHelloTimeoutMs) {
        m_message = QStringLiteral("no HELLO from %1 within %2 ms: is the spoonbot firmware flashed on it "
                                   "(115200 baud)?")
                        .arg(m_info.displayName)
                        .arg(kHelloTimeoutMs);
        return false;
    }
    if (sinceOpenMs >= kFirstHelloRequestMs + m_helloRequests * kHelloRequestIntervalMs) {
        ++m_helloRequests;
        m_channel.resynchronise();
        m_channel.send(proto::MsgType::HelloRequest, nullptr, 0, InFlightFrame{});
    }
    return true;
}

void Handshake::reconfigure()
{
    m_configPending = false;
    m_reconfiguring = true;
    sendAllConfigs();
}

void Handshake::sendAllConfigs()
{
    m_configAckedMask = 0;
    for (int j = 0; j < kJointCount; ++j)
        sendConfig(j, 1);
}

void Handshake::sendConfig(int joint, int attempt)
{
    proto::Config config;
    config.joint = static_cast<std::uint8_t>(joint);
    config.config = *toJointConfig(m_model, joint); // checked by acceptModel
    std::uint8_t body[proto::kMaxBodyBytes];
    const std::uint8_t length = config.pack(body);
    InFlightFrame record;
    record.joint = config.joint;
    record.attempt = attempt;
    m_channel.send(proto::MsgType::Config, body, length, record);
}

Handshake::ConfigAck Handshake::onConfigAck(const proto::Frame &frame, bool connecting,
                                            std::vector<InFlightFrame> &lost)
{
    proto::ConfigAck ack;
    if (!ack.unpack(frame.body, frame.bodyLength))
        return ConfigAck::Pending;
    m_channel.answer(frame.seq, lost);
    if (ack.joint >= kJointCount || !connecting)
        return ConfigAck::Pending;
    m_configAckedMask = static_cast<std::uint8_t>(m_configAckedMask | (1u << ack.joint));
    if (m_configAckedMask != kAllJoints)
        return ConfigAck::Pending;
    return std::exchange(m_reconfiguring, false) ? ConfigAck::Reconfigured : ConfigAck::Connected;
}

bool Handshake::resendConfig(const InFlightFrame &frame, bool connecting)
{
    if (frame.attempt >= kCommandAttempts || !connecting)
        return false;
    sendConfig(frame.joint, frame.attempt + 1);
    return true;
}

} // namespace spoonbot::link
