#include "link/planstreamer.h"

#include "link/fixedpoint.h"
#include "link/linkconstants.h"

#include <algorithm>
#include <cmath>

namespace spoonbot::link {

void PlanStreamer::begin(const ExecutablePlan &plan, const std::vector<JointVector> &positionsDeg, int fwCrcErrors)
{
    m_plan = plan;
    m_stream = SetpointStream(positionsDeg, m_nextPlanSeq);
    m_nextPlanSeq = m_stream.endSeq();
    m_active = true;
    m_startSent = false;
    m_wasStarved = false;
    m_summary = PlanSummary{};
    m_summary.durationS = plan.durationS;
    m_summary.setpoints = static_cast<int>(m_stream.size());
    m_countersAtStart = m_channel.counters();
    m_fwCrcErrorsAtStart = fwCrcErrors;
}

void PlanStreamer::abort()
{
    m_active = false;
    m_startSent = false;
}

void PlanStreamer::pump(int maxSetpointsPerFrame)
{
    if (!m_channel.isOpen() || !m_active)
        return;
    while (!m_stream.allSent()) {
        const proto::Setpoints batch = m_stream.nextBatch(static_cast<std::uint8_t>(maxSetpointsPerFrame));
        std::uint8_t body[proto::kMaxBodyBytes];
        const std::uint8_t length = batch.pack(body);
        // Encoded once: the window needs its wire size before it is sent.
        const QByteArray wire = m_channel.encode(proto::MsgType::Setpoints, body, length);
        if (!m_channel.window().fits(static_cast<std::uint16_t>(wire.size() + kStopReserveBytes), batch.count))
            break;
        InFlightFrame record;
        record.setpoints = batch.count;
        record.firstSeq = batch.firstSeq;
        m_channel.send(proto::MsgType::Setpoints, wire, record);
        m_stream.advance(batch.count);
    }
    if (!m_startSent && m_stream.acknowledged() >= std::min(m_stream.size(), kPrefillSetpoints)) {
        m_startSent = true;
        m_channel.sendCommand(proto::MsgType::Start);
    }
}

void PlanStreamer::countResent()
{
    m_channel.counters().resentSetpoints += static_cast<int>(m_stream.sent() - m_stream.acknowledged());
}

bool PlanStreamer::onReply(proto::Code error, std::uint16_t nextSeq)
{
    if (!m_active)
        return true;
    switch (error) {
    case proto::Code::Ok:
    case proto::Code::SeqReplay: // already buffered: skip ahead
        m_stream.acknowledge(nextSeq);
        return true;
    case proto::Code::SeqGap:
    case proto::Code::BufferFull:
        m_stream.acknowledge(nextSeq);
        if (!m_channel.window().hasSetpointsFrom(nextSeq)) {
            countResent();
            m_stream.rewindTo(nextSeq);
        }
        return true;
    case proto::Code::Stopped:
    case proto::Code::Faulted:
        return true; // the reply's state moves the link
    default:
        abort();
        return false;
    }
}

void PlanStreamer::onLost()
{
    // Later batches in flight will be NAKed SEQ_GAP and rewind the stream themselves.
    if (!m_active || m_channel.window().setpoints() != 0)
        return;
    countResent();
    m_stream.rewindTo(m_stream.seqOf(m_stream.acknowledged()));
}

std::optional<PlanStreamer::Played> PlanStreamer::track(const proto::Status &status, double periodS)
{
    const bool playing = status.state == proto::State::Running || status.state == proto::State::Paused;
    if (!m_active || !m_startSent || !playing || m_stream.acknowledged() == 0)
        return std::nullopt;
    // Played = acknowledged minus still buffered, both as the firmware counts them.
    const auto acked = m_stream.indexOf(status.nextSeq);
    if (!acked || *acked <= status.bufferFill)
        return std::nullopt;
    const std::size_t last = *acked - status.bufferFill - 1; // index of the setpoint commanded now
    const auto &planned = m_stream.cdeg(last);
    for (int j = 0; j < kJointCount; ++j) {
        const double errorDeg = std::abs(fromCdeg(status.commandedCdeg[j]) - fromCdeg(planned[static_cast<std::size_t>(j)]));
        m_summary.maxTrackingErrorDeg = std::max(m_summary.maxTrackingErrorDeg, errorDeg);
    }
    const bool starved = status.flags & proto::kFlagStarved;
    if (starved && !m_wasStarved && last + 1 < m_stream.size())
        ++m_channel.counters().planUnderruns;
    m_wasStarved = starved;
    Played played;
    played.tS = setpointTimeS(m_plan, periodS, last);
    played.phase = m_plan.phaseAt ? m_plan.phaseAt(played.tS) : std::string();
    played.last = last + 1 == m_stream.size();
    return played;
}

PlanSummary PlanStreamer::finish(int fwCrcErrors)
{
    abort();
    const LinkCounters &now = m_channel.counters();
    m_summary.planUnderruns = now.planUnderruns - m_countersAtStart.planUnderruns;
    m_summary.naks = now.naks - m_countersAtStart.naks;
    m_summary.replyTimeouts = now.replyTimeouts - m_countersAtStart.replyTimeouts;
    m_summary.resentSetpoints = now.resentSetpoints - m_countersAtStart.resentSetpoints;
    m_summary.crcErrors = now.rxCrcErrors - m_countersAtStart.rxCrcErrors + fwCrcErrors - m_fwCrcErrorsAtStart;
    return m_summary;
}

} // namespace spoonbot::link
