// RobotLink: executing a plan — checks, streaming under credit, progress, the end.

#include "link/fixedpoint.h"
#include "link/linkconstants.h"
#include "link/motiongate.h"
#include "link/robotlink.h"

#include <cmath>

namespace spoonbot::link {

VoidResult RobotLink::execute(const ExecutablePlan &plan)
{
    const auto reject = [this](Error error) -> VoidResult {
        fail(LinkErrorKind::PlanRejected, QString::fromStdString(error.message));
        return error;
    };
    if (m_state != LinkState::Ready)
        return reject(Error{ErrorCode::Infeasible,
                            "the robot link is " + stateName(m_state).toStdString()
                                + "; a plan needs it ready (connected, idle, no stop or fault latched)",
                            -1});
    MotionGate gate;
    gate.periodS = m_info.servoPeriodMs / 1000.0;
    gate.limits = m_model.limits;
    if (m_telemetry.servosPowered)
        gate.holdingDeg = m_telemetry.commandedDeg;
    gate.startToleranceDeg = kStartToleranceDeg;
    gate.maxSetpoints = kMaxPlanSetpoints;
    Result<std::vector<JointVector>> positions = passGate(plan, gate);
    if (!positions)
        return reject(positions.error());

    m_plan = plan;
    m_planDeg = std::move(positions).value();
    m_stream = SetpointStream(m_planDeg, m_nextPlanSeq);
    m_nextPlanSeq = m_stream.endSeq();
    m_planActive = true;
    m_startSent = false;
    m_wasStarved = false;
    m_summary = PlanSummary{};
    m_summary.durationS = plan.durationS;
    m_summary.setpoints = static_cast<int>(m_stream.size());
    m_countersAtStart = m_counters;
    m_fwCrcErrorsAtStart = m_telemetry.fwRxCrcErrors;
    setState(LinkState::Starting);
    pump();
    return Done{};
}

void RobotLink::stop()
{
    if (!m_transport)
        return;
    abortPlan();
    sendCommand(proto::MsgType::Stop); // never waits for credit
}

void RobotLink::pause()
{
    if (m_state == LinkState::Running)
        sendCommand(proto::MsgType::Pause);
}

void RobotLink::resume()
{
    if (m_state == LinkState::Paused)
        sendCommand(proto::MsgType::Resume);
}

void RobotLink::clearFault()
{
    if (m_state == LinkState::Stopped || m_state == LinkState::Faulted)
        sendCommand(proto::MsgType::Clear);
}

void RobotLink::pump()
{
    if (!m_transport || !m_planActive)
        return;
    while (!m_stream.allSent()) {
        const proto::Setpoints batch = m_stream.nextBatch(static_cast<std::uint8_t>(m_info.maxSetpointsPerFrame));
        std::uint8_t body[proto::kMaxBodyBytes];
        const std::uint8_t length = batch.pack(body);
        // Encoded once: the window needs its wire size before it is sent.
        const QByteArray wire = encodeNextFrame(proto::MsgType::Setpoints, body, length);
        if (!m_window.fits(static_cast<std::uint16_t>(wire.size() + kStopReserveBytes), batch.count))
            break;
        InFlightFrame record;
        record.setpoints = batch.count;
        record.firstSeq = batch.firstSeq;
        sendEncoded(proto::MsgType::Setpoints, wire, record);
        m_stream.advance(batch.count);
    }
    if (!m_startSent && m_stream.acknowledged() >= std::min(m_stream.size(), kPrefillSetpoints)) {
        m_startSent = true;
        sendCommand(proto::MsgType::Start);
    }
}

void RobotLink::onSetpointsReply(proto::Code error, std::uint16_t nextSeq)
{
    if (!m_planActive)
        return;
    switch (error) {
    case proto::Code::Ok:
    case proto::Code::SeqReplay: // already buffered: skip ahead
        m_stream.acknowledge(nextSeq);
        return;
    case proto::Code::SeqGap:
    case proto::Code::BufferFull:
        m_stream.acknowledge(nextSeq);
        if (!m_window.hasSetpointsFrom(nextSeq)) {
            m_counters.resentSetpoints += static_cast<int>(m_stream.sent() - m_stream.acknowledged());
            m_stream.rewindTo(nextSeq);
        }
        return;
    case proto::Code::Stopped:
    case proto::Code::Faulted:
        return; // the reply's state moves the link
    default:
        abortPlan();
        sendCommand(proto::MsgType::Stop);
        fail(LinkErrorKind::CommandRejected,
             QStringLiteral("the firmware rejected setpoints (%1); the plan was stopped")
                 .arg(QString::fromLatin1(proto::codeName(error))));
        return;
    }
}

void RobotLink::trackStatus(const proto::Status &status)
{
    const bool playing = status.state == proto::State::Running || status.state == proto::State::Paused;
    if (!m_planActive || !m_startSent || !playing || m_stream.acknowledged() == 0)
        return;
    // Played = acknowledged minus still buffered, both as the firmware counts them.
    const auto acked = m_stream.indexOf(status.nextSeq);
    if (!acked || *acked <= status.bufferFill)
        return;
    const std::size_t last = *acked - status.bufferFill - 1; // index of the setpoint commanded now
    const auto &planned = m_stream.cdeg(last);
    for (int j = 0; j < kJointCount; ++j) {
        const double errorDeg = std::abs(fromCdeg(status.commandedCdeg[j]) - fromCdeg(planned[static_cast<std::size_t>(j)]));
        m_summary.maxTrackingErrorDeg = std::max(m_summary.maxTrackingErrorDeg, errorDeg);
    }
    const bool starved = status.flags & proto::kFlagStarved;
    if (starved && !m_wasStarved && last + 1 < m_stream.size())
        ++m_counters.planUnderruns;
    m_wasStarved = starved;
    const double periodS = m_info.servoPeriodMs / 1000.0;
    const double tS = setpointTimeS(m_plan, periodS, last);
    emit progress(tS, m_plan.durationS, QString::fromStdString(m_plan.phaseAt ? m_plan.phaseAt(tS) : std::string()));
    if (last + 1 == m_stream.size())
        finishPlan();
}

void RobotLink::finishPlan()
{
    abortPlan();
    m_summary.planUnderruns = m_counters.planUnderruns - m_countersAtStart.planUnderruns;
    m_summary.naks = m_counters.naks - m_countersAtStart.naks;
    m_summary.replyTimeouts = m_counters.replyTimeouts - m_countersAtStart.replyTimeouts;
    m_summary.resentSetpoints = m_counters.resentSetpoints - m_countersAtStart.resentSetpoints;
    m_summary.crcErrors = m_counters.rxCrcErrors - m_countersAtStart.rxCrcErrors + m_telemetry.fwRxCrcErrors
                          - m_fwCrcErrorsAtStart;
    // The end of a plan starves the firmware on purpose; park it in IDLE, holding the pose.
    sendCommand(proto::MsgType::Pause);
    sendCommand(proto::MsgType::Clear);
    setState(LinkState::Ready);
    emit finished(m_summary);
}

void RobotLink::abortPlan()
{
    m_planActive = false;
    m_startSent = false;
}

} // namespace spoonbot::link
