#include "cycle/quinticpiece.h"

#include "trajectory/polynomialbasis.h"

#include <algorithm>

namespace spoonbot {

QuinticPiece::QuinticPiece(const JointState &start, const JointState &end, double durationS)
    : m_durationS(durationS)
{
    const double h = durationS;
    const JointVector delta = end.q - start.q;
    const JointVector v0 = start.v * h;
    const JointVector v1 = end.v * h;
    const JointVector a0 = start.a * h * h;
    const JointVector a1 = end.a * h * h;
    // Closed-form quintic Hermite coefficients in tau (v scaled by T, a by T^2).
    m_c.row(0) = start.q.transpose();
    m_c.row(1) = v0.transpose();
    m_c.row(2) = (0.5 * a0).transpose();
    m_c.row(3) = (10.0 * delta - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1).transpose();
    m_c.row(4) = (-15.0 * delta + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1).transpose();
    m_c.row(5) = (6.0 * delta - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1).transpose();
}

QuinticPiece QuinticPiece::stretched(double k) const
{
    // In normalised time the path is the same polynomial; only T changes.
    QuinticPiece out;
    out.m_c = m_c;
    out.m_durationS = m_durationS * k;
    return out;
}

JointState QuinticPiece::at(double tS) const
{
    const double tau = std::clamp(tS / m_durationS, 0.0, 1.0);
    const auto value = evaluatePolynomial<JointVector>(
        [this](int k) -> JointVector { return m_c.row(k).transpose(); }, 5, tau, JointVector::Zero());
    const double inv = 1.0 / m_durationS;
    JointState s;
    s.q = value.p;
    s.v = value.d1 * inv;
    s.a = value.d2 * (inv * inv);
    s.j = value.d3 * (inv * inv * inv);
    return s;
}

JointSample QuinticPiece::jointAt(int joint, double tS) const
{
    const double tau = std::clamp(tS / m_durationS, 0.0, 1.0);
    const auto value = evaluatePolynomial<double>([this, joint](int k) { return m_c(k, joint); }, 5, tau, 0.0);
    const double inv = 1.0 / m_durationS;
    return JointSample{value.p, value.d1 * inv, value.d2 * inv * inv, value.d3 * inv * inv * inv};
}

} // namespace spoonbot
