#include "cycle/cartesianpiece.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

CartesianPiece::CartesianPiece(std::vector<JointVector> nodesDeg, double lengthMm, Trajectory timing)
    : m_nodesDeg(std::move(nodesDeg))
    , m_lengthMm(lengthMm)
    , m_timing(std::move(timing))
{
    const int n = static_cast<int>(m_nodesDeg.size());
    m_stepMm = lengthMm / (n - 1);
    m_secondDerivatives.assign(static_cast<std::size_t>(n), JointVector::Zero());
    if (n < 3)
        return;
    // Natural spline on a uniform grid: M[i-1] + 4 M[i] + M[i+1] = 6 (q[i-1] - 2 q[i] + q[i+1]) / h^2,
    // M[0] = M[n-1] = 0, solved by the Thomas algorithm for all joints at once.
    const double h2 = m_stepMm * m_stepMm;
    std::vector<double> c(static_cast<std::size_t>(n), 0.0);
    std::vector<JointVector> d(static_cast<std::size_t>(n), JointVector::Zero());
    for (int i = 1; i < n - 1; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const JointVector r = 6.0 * (m_nodesDeg[u - 1] - 2.0 * m_nodesDeg[u] + m_nodesDeg[u + 1]) / h2;
        const double denominator = 4.0 - c[u - 1];
        c[u] = 1.0 / denominator;
        d[u] = (r - d[u - 1]) / denominator;
    }
    for (int i = n - 2; i >= 1; --i) {
        const auto u = static_cast<std::size_t>(i);
        m_secondDerivatives[u] = d[u] - c[u] * m_secondDerivatives[u + 1];
    }
}

CartesianPiece::SplineValue CartesianPiece::splineAt(double sMm) const
{
    const int last = static_cast<int>(m_nodesDeg.size()) - 2;
    const int i = std::clamp(static_cast<int>(std::floor(sMm / m_stepMm)), 0, last);
    const auto u = static_cast<std::size_t>(i);
    const double h = m_stepMm;
    const double x = std::clamp(sMm - i * h, 0.0, h);
    const JointVector &q0 = m_nodesDeg[u];
    const JointVector &q1 = m_nodesDeg[u + 1];
    const JointVector &m0 = m_secondDerivatives[u];
    const JointVector &m1 = m_secondDerivatives[u + 1];
    // Cubic on [0, h]: q0 + b x + m0/2 x^2 + (m1 - m0)/(6h) x^3.
    const JointVector b = (q1 - q0) / h - h * (2.0 * m0 + m1) / 6.0;
    const JointVector cubic = (m1 - m0) / (6.0 * h);
    SplineValue v;
    v.q = q0 + x * (b + x * (0.5 * m0 + x * cubic));
    v.d1 = b + x * (m0 + 3.0 * x * cubic);
    v.d2 = m0 + 6.0 * x * cubic;
    v.d3 = 6.0 * cubic;
    return v;
}

JointState CartesianPiece::at(double tS) const
{
    const JointSample s = pathAt(tS);
    const SplineValue q = splineAt(s.qDeg);
    JointState out;
    out.q = q.q;
    out.v = q.d1 * s.vDegS;
    out.a = q.d2 * (s.vDegS * s.vDegS) + q.d1 * s.aDegS2;
    out.j = q.d3 * (s.vDegS * s.vDegS * s.vDegS) + 3.0 * q.d2 * (s.vDegS * s.aDegS2) + q.d1 * s.jDegS3;
    return out;
}

JointSample CartesianPiece::jointAt(int joint, double tS) const
{
    const JointState state = at(tS);
    return JointSample{state.q[joint], state.v[joint], state.a[joint], state.j[joint]};
}

} // namespace spoonbot
