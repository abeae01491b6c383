#include "trajectory/jerkshape.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

JerkShape JerkShape::lspb(double blendFraction)
{
    const double b = blendFraction;
    const double accel = 1.0 / (b * (1.0 - b)); // cruise speed accel * b covers 1 in 1 - b
    JerkShape shape;
    shape.append(b, accel, 0.0);
    shape.append(1.0 - 2.0 * b, 0.0, 0.0);
    shape.append(b, -accel, 0.0);
    return shape;
}

JerkShape JerkShape::sCurve(double jerkFraction, double accelFraction)
{
    const double tj = jerkFraction;
    const double ta = accelFraction;
    const double tv = 1.0 - 2.0 * ta;
    // Peak speed jerk * tj * (ta - tj) held for ta + tv covers the unit move.
    const double jerk = 1.0 / (tj * (ta - tj) * (ta + tv));
    const double accel = jerk * tj;
    JerkShape shape;
    shape.append(tj, 0.0, jerk);
    shape.append(ta - 2.0 * tj, accel, 0.0);
    shape.append(tj, accel, -jerk);
    shape.append(tv, 0.0, 0.0);
    shape.append(tj, 0.0, -jerk);
    shape.append(ta - 2.0 * tj, -accel, 0.0);
    shape.append(tj, -accel, jerk);
    return shape;
}

void JerkShape::append(double length, double a0, double jerk)
{
    if (!(length > 0.0))
        return;
    Segment next{0.0, 0.0, 0.0, a0, jerk};
    if (m_count > 0) {
        const Segment &last = m_segments[static_cast<std::size_t>(m_count - 1)];
        next.tau0 = last.tau0 + m_lastLength;
        const double dt = m_lastLength;
        next.v0 = last.v0 + (last.a0 + 0.5 * last.jerk * dt) * dt;
        next.s0 = last.s0 + (last.v0 + (0.5 * last.a0 + last.jerk * dt / 6.0) * dt) * dt;
    }
    m_segments[static_cast<std::size_t>(m_count++)] = next;
    m_lastLength = length;
}

PolynomialValue<double> JerkShape::at(double tau) const
{
    tau = std::clamp(tau, 0.0, 1.0);
    int i = 0;
    while (i + 1 < m_count && tau >= m_segments[static_cast<std::size_t>(i + 1)].tau0)
        ++i;
    const Segment &seg = m_segments[static_cast<std::size_t>(i)];
    const double dt = tau - seg.tau0;
    const double a = seg.a0 + seg.jerk * dt;
    const double v = seg.v0 + (seg.a0 + 0.5 * seg.jerk * dt) * dt;
    const double s = seg.s0 + (seg.v0 + (0.5 * seg.a0 + seg.jerk * dt / 6.0) * dt) * dt;
    return PolynomialValue<double>{s, v, a, seg.jerk};
}

NormalisedShape lspbForLimits(double kvS, double kaS2)
{
    if (!(kvS > 0.0))
        return NormalisedShape{JerkShape::lspb(0.5), 0.0};
    if (kvS * kvS <= kaS2) // the speed limit is never reached: triangular velocity
        return NormalisedShape{JerkShape::lspb(0.5), 2.0 * std::sqrt(kaS2)};
    return NormalisedShape{JerkShape::lspb(kaS2 / (kvS * kvS + kaS2)), kvS + kaS2 / kvS};
}

NormalisedShape sCurveForLimits(double kvS, double kaS2, double kjS3)
{
    if (!(kvS > 0.0))
        return NormalisedShape{JerkShape::sCurve(0.25, 0.5), 0.0};
    // Unit move of a virtual joint (Biagiotti & Melchiorri, double-S, rest to rest).
    const double vMax = 1.0 / kvS;
    const double aMax = 1.0 / kaS2;
    const double jMax = 1.0 / kjS3;
    double tj = 0.0;
    double ta = 0.0;
    if (vMax * jMax >= aMax * aMax) {
        tj = aMax / jMax;
        ta = tj + vMax / aMax;
    } else {
        tj = std::sqrt(vMax / jMax);
        ta = 2.0 * tj;
    }
    double tv = 1.0 / vMax - ta;
    if (tv < 0.0) { // the speed limit is not reached
        tv = 0.0;
        if (1.0 >= 2.0 * aMax * aMax * aMax / (jMax * jMax)) {
            tj = aMax / jMax;
            ta = 0.5 * tj + std::sqrt(0.25 * tj * tj + 1.0 / aMax);
        } else {
            tj = std::cbrt(1.0 / (2.0 * jMax));
            ta = 2.0 * tj;
        }
    }
    const double total = 2.0 * ta + tv;
    return NormalisedShape{JerkShape::sCurve(tj / total, ta / total), total};
}

} // namespace spoonbot
