#include "cycle/jointplan.h"

#include "common/numberformat.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

JointState motionAt(const SegmentMotion &motion, double localS)
{
    return std::visit([localS](const auto &m) { return m.at(localS); }, motion);
}

double motionDurationS(const SegmentMotion &motion)
{
    return std::visit([](const auto &m) { return m.durationS(); }, motion);
}

void JointPlan::append(std::string phase, SegmentMotion motion, bool carrying)
{
    const double durationS = motionDurationS(motion);
    m_segments.push_back(PlanSegment{std::move(phase), m_durationS, durationS, carrying, std::move(motion)});
    m_durationS += durationS;
}

void JointPlan::append(const JointPlan &other)
{
    for (const PlanSegment &segment : other.m_segments)
        append(segment.phase, segment.motion, segment.carrying);
}

int JointPlan::segmentIndexAt(double tS) const
{
    const auto later = std::upper_bound(m_segments.begin(), m_segments.end(), tS,
                                        [](double t, const PlanSegment &s) { return t < s.startS; });
    const auto index = static_cast<int>(later - m_segments.begin()) - 1;
    return std::clamp(index, 0, static_cast<int>(m_segments.size()) - 1);
}

JointState JointPlan::at(double tS) const
{
    if (m_segments.empty())
        return JointState{};
    if (tS < 0.0 || tS > m_durationS) {
        const PlanSegment &end = tS < 0.0 ? m_segments.front() : m_segments.back();
        JointState rest;
        rest.q = motionAt(end.motion, tS < 0.0 ? 0.0 : end.durationS).q;
        return rest;
    }
    const PlanSegment &segment = m_segments[static_cast<std::size_t>(segmentIndexAt(tS))];
    return motionAt(segment.motion, tS - segment.startS);
}

const std::string &JointPlan::phaseAt(double tS) const
{
    static const std::string none;
    return m_segments.empty() ? none : m_segments[static_cast<std::size_t>(segmentIndexAt(tS))].phase;
}

std::vector<PhaseSpan> JointPlan::phases() const
{
    std::vector<PhaseSpan> spans;
    for (const PlanSegment &segment : m_segments) {
        if (!spans.empty() && spans.back().phase == segment.phase)
            spans.back().durationS += segment.durationS;
        else
            spans.push_back(PhaseSpan{segment.phase, segment.startS, segment.durationS});
    }
    return spans;
}

Result<std::vector<TimedJointState>> JointPlan::sample(double rateHz) const
{
    if (!std::isfinite(rateHz) || rateHz <= 0.0)
        return Error{ErrorCode::InvalidArgument, "sample rate is " + formatNumber(rateHz, 6) + " Hz; must be > 0"};
    const double count = std::floor(m_durationS * rateHz) + 2.0;
    if (count > static_cast<double>(Trajectory::kMaxSamples)) {
        return Error{ErrorCode::InvalidArgument, "sample rate " + formatNumber(rateHz, 6) + " Hz gives "
                                                     + formatNumber(count, 6) + " samples; at most "
                                                     + std::to_string(Trajectory::kMaxSamples)};
    }
    std::vector<TimedJointState> samples;
    samples.reserve(static_cast<std::size_t>(count));
    for (std::size_t k = 0;; ++k) {
        const double tS = static_cast<double>(k) / rateHz;
        if (tS >= m_durationS)
            break;
        samples.push_back(TimedJointState{tS, at(tS)});
    }
    samples.push_back(TimedJointState{m_durationS, at(m_durationS)});
    return samples;
}

} // namespace spoonbot
