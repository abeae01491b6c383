#include "trajectory/extremalpath.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

ExtremalPath::ExtremalPath(const JerkLimits &limits, double v0DegS, double a0DegS2, double vfDegS, int direction)
    : m_lim(limits), m_v0(direction * v0DegS), m_a0(direction * a0DegS2), m_vf(direction * vfDegS),
      m_direction(direction)
{
    const double vMax = m_lim.maxVelocityDegS;
    const double aMax = m_lim.maxAccelDegS2;
    const double jMax = m_lim.maxJerkDegS3;
    const double a0Sq2 = m_a0 * m_a0 / 2.0;
    // Hold at aMax that brings the peak velocity (after ramping back to a = 0) to v.
    const auto holdForPeak = [&](double v) { return (v - m_v0) / aMax - (2.0 * aMax * aMax - 2.0 * a0Sq2) / (2.0 * jMax * aMax); };
    // Velocity reached by ramping the start acceleration to 0 at full jerk.
    const double vNatural = m_v0 + m_a0 * std::abs(m_a0) / (2.0 * jMax);
    if (m_vf <= vNatural) {
        m_startShape = Shape{m_a0, 0.0, 0.0}; // the goal lies on the way down already
    } else {
        const double a1 = std::sqrt(jMax * (m_vf - m_v0) + a0Sq2); // peak velocity = vf
        m_hasA = a1 <= aMax;
        m_startShape = m_hasA ? Shape{a1, 0.0, 0.0, true} : Shape{aMax, std::max(0.0, holdForPeak(m_vf)), 0.0, true};
    }
    const double a1AtVMax = std::sqrt(std::max(0.0, jMax * (vMax - m_v0) + a0Sq2)); // peak velocity = vMax
    if (!m_hasA)
        m_endAShape = m_startShape;
    else
        m_endAShape = a1AtVMax <= m_startShape.a1 ? m_startShape : Shape{std::min(aMax, a1AtVMax), 0.0, 0.0};
    const bool hasB = a1AtVMax > aMax; // vMax needs a hold at aMax
    const double holdAtVMax = holdForPeak(vMax);
    if (!hasB)
        m_cruiseShape = m_endAShape;
    else if (!m_hasA && holdAtVMax <= m_startShape.t2)
        m_cruiseShape = m_startShape; // the goal velocity is vMax
    else
        m_cruiseShape = Shape{aMax, holdAtVMax, 0.0};

    m_tStartS = total(phases(m_startShape));
    m_tEndAS = std::max(m_tStartS, total(phases(m_endAShape)));
    const Phases cruiseStart = phases(m_cruiseShape);
    m_tCruiseS = std::max(m_tEndAS, total(cruiseStart));
    m_cruiseStart = Point{m_tCruiseS, m_direction * distanceOf(cruiseStart)};
    m_k = jMax * (m_v0 - m_vf) - m_a0 * m_a0 / 2.0;
    const double vA = m_v0 + (aMax * aMax - m_a0 * m_a0) / (2.0 * jMax);
    m_wOffset = aMax * aMax / 2.0 + jMax * (vA - m_vf);
    if (m_hasA)
        addBranches(false, m_startShape.a1, m_endAShape.a1);
    if (hasB)
        addBranches(true, m_hasA ? 0.0 : m_startShape.t2, m_cruiseShape.t2);
}

void ExtremalPath::addBranches(bool holdsAMax, double begin, double end)
{
    if (!(end > begin))
        return;
    const double aSq = m_lim.maxAccelDegS2 * m_lim.maxAccelDegS2;
    const double jA = m_lim.maxJerkDegS3 * m_lim.maxAccelDegS2;
    // Cut where the second peak reaches -aMax (a5^2 = aMax^2): on piece A at
    // a1 = +-sqrt(aMax^2 - K), on piece B at one hold.
    double cuts[4] = {begin, end, end, end};
    int n = 2;
    const double rootA = std::sqrt(std::max(0.0, aSq - m_k));
    const double candidates[2] = {holdsAMax ? (aSq - m_wOffset) / jA : -rootA, rootA};
    for (int i = 0; i < (holdsAMax ? 1 : 2); ++i) {
        const double c = candidates[i];
        if (c > cuts[n - 2] && c < end) {
            cuts[n - 1] = c;
            cuts[n++] = end;
        }
    }
    for (int i = 0; i + 1 < n && m_branchCount < kMaxBranches; ++i) {
        Branch b{holdsAMax, BranchMap::Linear, cuts[i], cuts[i + 1], cuts[i], cuts[i + 1]};
        const double mid = (cuts[i] + cuts[i + 1]) / 2.0;
        const bool secondPeakHeld = (holdsAMax ? m_wOffset + jA * mid : mid * mid + m_k) > aSq;
        if (!secondPeakHeld && holdsAMax) {
            b.map = BranchMap::SquareRoot;
            b.from = std::sqrt(std::max(0.0, m_wOffset + jA * b.begin));
            b.to = std::sqrt(std::max(0.0, m_wOffset + jA * b.end));
        } else if (!secondPeakHeld) {
            const auto z = [&](double a1) { return a1 + std::sqrt(std::max(0.0, a1 * a1 + m_k)); };
            // z degenerates when K = 0 (every braking-start member is then the same motion).
            if (z(b.begin) > 0.0 && z(b.end) - z(b.begin) > 1e-12 * z(b.end)) {
                b.map = BranchMap::Hyperbolic;
                b.from = z(b.begin);
                b.to = z(b.end);
            }
        }
        m_branches[m_branchCount++] = b;
    }
}

double ExtremalPath::parameterOf(const Branch &b, double u) const
{
    if (u <= 0.0)
        return b.begin;
    if (u >= 1.0)
        return b.end;
    const double x = b.from + (b.to - b.from) * u;
    switch (b.map) {
    case BranchMap::Hyperbolic: return std::clamp((x - m_k / x) / 2.0, b.begin, b.end);
    case BranchMap::SquareRoot:
        return std::clamp((x * x - m_wOffset) / (m_lim.maxJerkDegS3 * m_lim.maxAccelDegS2), b.begin, b.end);
    case BranchMap::Linear: break;
    }
    return x;
}

ExtremalPath::BranchPoint ExtremalPath::branchPoint(int branch, double u) const
{
    const Branch &b = m_branches[branch];
    const Phases p = phases(shapeOf(b.holdsAMax, parameterOf(b, u)));
    double scale = 1.0;
    if (b.map == BranchMap::Hyperbolic) {
        const double z = b.from + (b.to - b.from) * std::clamp(u, 0.0, 1.0);
        scale = z * z * z;
    }
    return BranchPoint{Point{total(p), m_direction * distanceOf(p)}, scale};
}

ExtremalPath::Shape ExtremalPath::shapeOf(bool holdsAMax, double parameter) const
{
    const Shape &start = m_startShape;
    if (holdsAMax != m_hasA && parameter <= (holdsAMax ? start.t2 : start.a1))
        return start;
    return holdsAMax ? Shape{m_lim.maxAccelDegS2, parameter, 0.0} : Shape{parameter, 0.0, 0.0};
}

ExtremalPath::Phases ExtremalPath::phases(const Shape &s) const
{
    const double aMax = m_lim.maxAccelDegS2;
    const double jMax = m_lim.maxJerkDegS3;
    const double t1 = std::max(0.0, (s.a1 - m_a0) / jMax);
    const double v2 = m_v0 + (s.a1 * s.a1 - m_a0 * m_a0) / (2.0 * jMax) + s.a1 * s.t2;
    // Second peak a5 <= min(a1, 0), from the velocity that is left to lose.
    const double low = std::min(s.a1, 0.0);
    const double a5Sq = s.landsOnGoal ? low * low : std::max(s.a1 * s.a1 / 2.0 + jMax * (v2 - m_vf), low * low);
    double a5 = -std::sqrt(a5Sq);
    double t6 = 0.0;
    if (a5Sq > aMax * aMax) {
        a5 = -aMax;
        t6 = std::max(0.0, (v2 - m_vf + (s.a1 * s.a1 - 2.0 * aMax * aMax) / (2.0 * jMax)) / aMax);
    }
    return Phases{{t1, s.t2, std::max(s.a1, 0.0) / jMax, s.cruiseS, (low - a5) / jMax, t6, -a5 / jMax},
                  {jMax, 0.0, -jMax, 0.0, -jMax, 0.0, jMax}};
}

double ExtremalPath::total(const Phases &p)
{
    double t = 0.0;
    for (double ti : p.t)
        t += ti;
    return t;
}

double ExtremalPath::distanceOf(const Phases &p) const
{
    JerkState s{0.0, m_v0, m_a0};
    for (int i = 0; i < 7; ++i)
        s = advance(s, p.jerk[i], p.t[i]);
    return s.positionDeg;
}

ExtremalPath::Shape ExtremalPath::closer(const Shape &x, const Shape &y, double durationS) const
{
    return std::abs(total(phases(x)) - durationS) <= std::abs(total(phases(y)) - durationS) ? x : y;
}

ExtremalPath::Shape ExtremalPath::solvePieceA(double durationS) const
{
    const double aMax = m_lim.maxAccelDegS2;
    const double jMax = m_lim.maxJerkDegS3;
    const double lo = m_startShape.a1;
    const double hi = m_endAShape.a1;
    // No hold at a5: T = (2 a1 - a0 + 2 sqrt(a1^2 + K)) / J.
    const double r = jMax * durationS + m_a0;
    const double k = jMax * (m_v0 - m_vf) - m_a0 * m_a0 / 2.0;
    const double a1Free = r > 0.0 ? (r * r - 4.0 * k) / (4.0 * r) : lo;
    // Hold at a5 = -aMax: a1^2 + 2 aMax a1 + c0 = 0.
    const double c0 = aMax * (2.0 * aMax - m_a0) + jMax * (m_v0 - m_vf) - (m_a0 * m_a0 + 2.0 * aMax * aMax) / 2.0
                      - jMax * aMax * durationS;
    const double a1Held = -aMax + std::sqrt(std::max(0.0, aMax * aMax - c0));
    return closer(Shape{std::clamp(a1Free, lo, hi), 0.0, 0.0}, Shape{std::clamp(a1Held, lo, hi), 0.0, 0.0}, durationS);
}

ExtremalPath::Shape ExtremalPath::solvePieceB(double durationS) const
{
    const double aMax = m_lim.maxAccelDegS2;
    const double jMax = m_lim.maxJerkDegS3;
    const double lo = m_hasA ? 0.0 : m_startShape.t2;
    const double hi = m_cruiseShape.t2;
    const double t1 = (aMax - m_a0) / jMax;
    const double vA = m_v0 + (aMax * aMax - m_a0 * m_a0) / (2.0 * jMax); // velocity when aMax is reached
    // No hold at a5: t2 + 2 sigma = R with sigma = |a5| / J.
    const double r = durationS - t1 - aMax / jMax;
    const double m = aMax * aMax / 2.0 + jMax * (vA - m_vf) + jMax * aMax * r;
    const double sigma = (-aMax + std::sqrt(std::max(0.0, aMax * aMax + m))) / jMax;
    const double t2Free = r - 2.0 * sigma;
    // Hold at a5 = -aMax: T is linear in t2.
    const double t2Held = (durationS - t1 - 3.0 * aMax / jMax - (vA - m_vf) / aMax + aMax / (2.0 * jMax)) / 2.0;
    return closer(Shape{aMax, std::clamp(t2Free, lo, hi), 0.0}, Shape{aMax, std::clamp(t2Held, lo, hi), 0.0}, durationS);
}

ExtremalPath::Shape ExtremalPath::shapeAt(double durationS) const
{
    if (durationS <= m_tStartS)
        return m_startShape;
    if (durationS >= m_tCruiseS)
        return Shape{m_cruiseShape.a1, m_cruiseShape.t2, durationS - m_tCruiseS};
    if (durationS >= m_tEndAS)
        return solvePieceB(durationS);
    return solvePieceA(durationS);
}

double ExtremalPath::distanceDeg(double durationS) const
{
    if (durationS >= m_tCruiseS)
        return m_cruiseStart.distanceDeg + cruiseVelocityDegS() * (durationS - m_tCruiseS);
    return m_direction * distanceOf(phases(shapeAt(durationS)));
}

JerkProfile ExtremalPath::profile(double durationS) const
{
    const Phases p = phases(shapeAt(durationS));
    JerkProfile out(JerkState{0.0, m_direction * m_v0, m_direction * m_a0});
    for (int i = 0; i < 7; ++i)
        out.append(p.t[i], m_direction * p.jerk[i]);
    return out;
}

} // namespace spoonbot
