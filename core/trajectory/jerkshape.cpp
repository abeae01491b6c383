#include "trajectory/jerkshape.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

JerkShape JerkShape::lspb(double blendFraction)
{
    const double b = blendFraction;
    const double accel = 1.0 / (b * (1.0 - b)); // cruise speed accel * b covers 1 in 1 - b
    JerkShape shape;
    shape.append(b, accel);
    shape.append(1.0 - 2.0 * b, 0.0);
    shape.append(b, -accel);
    return shape;
}

void JerkShape::append(double length, double a0)
{
    if (!(length > 0.0))
        return;
    Segment next{0.0, 0.0, 0.0, a0};
    if (m_count > 0) {
        const Segment &last = m_segments[static_cast<std::size_t>(m_count - 1)];
        next.tau0 = last.tau0 + m_lastLength;
        const double dt = m_lastLength;
        next.v0 = last.v0 + last.a0 * dt;
        next.s0 = last.s0 + (last.v0 + 0.5 * last.a0 * dt) * dt;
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
    const double v = seg.v0 + seg.a0 * dt;
    const double s = seg.s0 + (seg.v0 + 0.5 * seg.a0 * dt) * dt;
    return PolynomialValue<double>{s, v, seg.a0, 0.0};
}

NormalisedShape lspbForLimits(double kvS, double kaS2)
{
    if (!(kvS > 0.0))
        return NormalisedShape{JerkShape::lspb(0.5), 0.0};
    if (kvS * kvS <= kaS2) // the speed limit is never reached: triangular velocity
        return NormalisedShape{JerkShape::lspb(0.5), 2.0 * std::sqrt(kaS2)};
    return NormalisedShape{JerkShape::lspb(kaS2 / (kvS * kvS + kaS2)), kvS + kaS2 / kvS};
}

} // namespace spoonbot
