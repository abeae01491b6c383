#include "trajectory/jerkprofile.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace spoonbot {

JerkState advance(const JerkState &s, double jerkDegS3, double durationS)
{
    const double t = durationS;
    const double t2 = t * t;
    return JerkState{
        s.positionDeg + t * s.velocityDegS + t2 * s.accelDegS2 / 2.0 + t2 * t * jerkDegS3 / 6.0,
        s.velocityDegS + t * s.accelDegS2 + t2 * jerkDegS3 / 2.0,
        s.accelDegS2 + t * jerkDegS3,
    };
}

void JerkProfile::append(double durationS, double jerkDegS3)
{
    if (!(durationS > 0.0))
        return;
    assert(m_count < kMaxPhases);
    m_phases[static_cast<std::size_t>(m_count++)] = JerkPhase{durationS, jerkDegS3};
}

JerkProfile JerkProfile::blend(const JerkProfile &a, const JerkProfile &b, double weight)
{
    JerkProfile out(a.m_start);
    int ia = 0;
    int ib = 0;
    double leftA = a.m_count > 0 ? a.m_phases[0].durationS : 0.0; // time left in phase ia
    double leftB = b.m_count > 0 ? b.m_phases[0].durationS : 0.0;
    while (ia < a.m_count && ib < b.m_count) {
        const double step = std::min(leftA, leftB);
        const double ja = a.m_phases[static_cast<std::size_t>(ia)].jerkDegS3;
        const double jb = b.m_phases[static_cast<std::size_t>(ib)].jerkDegS3;
        out.append(step, (1.0 - weight) * ja + weight * jb);
        leftA -= step;
        leftB -= step;
        // The shorter phase ends; a sliver the other leaves behind (round-off) ends too.
        if (leftA <= leftB * 1e-14 && ++ia < a.m_count)
            leftA += a.m_phases[static_cast<std::size_t>(ia)].durationS;
        if (leftB <= leftA * 1e-14 && ++ib < b.m_count)
            leftB += b.m_phases[static_cast<std::size_t>(ib)].durationS;
    }
    return out;
}

JerkProfile JerkProfile::timeScaled(double factor) const
{
    JerkProfile out(JerkState{m_start.positionDeg, m_start.velocityDegS / factor, m_start.accelDegS2 / (factor * factor)});
    for (int i = 0; i < m_count; ++i) {
        const JerkPhase &p = m_phases[static_cast<std::size_t>(i)];
        out.append(p.durationS * factor, p.jerkDegS3 / (factor * factor * factor));
    }
    return out;
}

double JerkProfile::durationS() const
{
    double t = 0.0;
    for (int i = 0; i < m_count; ++i)
        t += m_phases[static_cast<std::size_t>(i)].durationS;
    return t;
}

JerkState JerkProfile::at(double tS) const
{
    JerkState s = m_start;
    double left = std::max(tS, 0.0);
    for (int i = 0; i < m_count; ++i) {
        const JerkPhase &p = m_phases[static_cast<std::size_t>(i)];
        if (left <= p.durationS || i + 1 == m_count)
            return advance(s, p.jerkDegS3, std::min(left, p.durationS));
        s = advance(s, p.jerkDegS3, p.durationS);
        left -= p.durationS;
    }
    return s;
}

double JerkProfile::jerkAt(double tS) const
{
    double begin = 0.0;
    for (int i = 0; i < m_count; ++i) {
        const JerkPhase &p = m_phases[static_cast<std::size_t>(i)];
        if (tS < begin + p.durationS || i + 1 == m_count)
            return p.jerkDegS3;
        begin += p.durationS;
    }
    return 0.0;
}

JerkState JerkProfile::end() const
{
    JerkState s = m_start;
    for (int i = 0; i < m_count; ++i)
        s = advance(s, m_phases[static_cast<std::size_t>(i)].jerkDegS3, m_phases[static_cast<std::size_t>(i)].durationS);
    return s;
}

JerkPeaks JerkProfile::peaks() const
{
    JerkState s = m_start;
    JerkPeaks peak{std::abs(s.velocityDegS), std::abs(s.accelDegS2), 0.0};
    for (int i = 0; i < m_count; ++i) {
        const JerkPhase &p = m_phases[static_cast<std::size_t>(i)];
        const JerkState e = advance(s, p.jerkDegS3, p.durationS);
        peak.jerkDegS3 = std::max(peak.jerkDegS3, std::abs(p.jerkDegS3));
        peak.accelDegS2 = std::max(peak.accelDegS2, std::abs(e.accelDegS2));
        peak.velocityDegS = std::max(peak.velocityDegS, std::abs(e.velocityDegS));
        // Velocity is extremal inside the phase where the acceleration passes through zero.
        if (p.jerkDegS3 != 0.0) {
            const double tZero = -s.accelDegS2 / p.jerkDegS3;
            if (tZero > 0.0 && tZero < p.durationS)
                peak.velocityDegS = std::max(peak.velocityDegS, std::abs(advance(s, p.jerkDegS3, tZero).velocityDegS));
        }
        s = e;
    }
    return peak;
}

} // namespace spoonbot
