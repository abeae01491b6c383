#include "cycle/cartesianpiece.h"

#include "trajectory/metrics.h"
#include "trajectory/polynomialbasis.h"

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
    // Not-a-knot spline on a uniform grid: M[i-1] + 4 M[i] + M[i+1] = 6 (q[i-1] - 2 q[i] + q[i+1]) / h^2
    // with q''' continuous across the second and the second-last node (M[0] = 2 M[1] - M[2], and so
    // at the far end). Its error is O(h^4) up to the ends, where a natural spline's (M = 0) is
    // O(h^2), so a line needs fewer IK nodes. Thomas algorithm, all joints at once.
    const double h2 = m_stepMm * m_stepMm;
    const int last = n - 2; // interior unknowns 1..last
    std::vector<double> c(static_cast<std::size_t>(n), 0.0);
    std::vector<JointVector> d(static_cast<std::size_t>(n), JointVector::Zero());
    for (int i = 1; i <= last; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const JointVector r = 6.0 * (m_nodesDeg[u - 1] - 2.0 * m_nodesDeg[u] + m_nodesDeg[u + 1]) / h2;
        const double lower = i == 1 || i == last ? 0.0 : 1.0;
        const double upper = i == 1 || i == last ? 0.0 : 1.0;
        const double denominator = (i == 1 || i == last ? 6.0 : 4.0) - lower * c[u - 1];
        c[u] = upper / denominator;
        d[u] = (r - lower * d[u - 1]) / denominator;
    }
    for (int i = last; i >= 1; --i) {
        const auto u = static_cast<std::size_t>(i);
        m_secondDerivatives[u] = d[u] - c[u] * m_secondDerivatives[u + 1]; // M[n-1] is still 0 here
    }
    const auto end = static_cast<std::size_t>(n - 1);
    if (n == 3) { // one parabola through the three nodes
        m_secondDerivatives[0] = m_secondDerivatives[end] = m_secondDerivatives[1];
        return;
    }
    m_secondDerivatives[0] = 2.0 * m_secondDerivatives[1] - m_secondDerivatives[2];
    m_secondDerivatives[end] = 2.0 * m_secondDerivatives[end - 1] - m_secondDerivatives[end - 2];
}

void CartesianPiece::intervalCoefficients(std::size_t i, JointVector &b, JointVector &c) const
{
    // Cubic on [0, h] with q''(0) = m0, q''(h) = m1 and the node values at both ends.
    const double h = m_stepMm;
    const JointVector &m0 = m_secondDerivatives[i];
    const JointVector &m1 = m_secondDerivatives[i + 1];
    b = (m_nodesDeg[i + 1] - m_nodesDeg[i]) / h - h * (2.0 * m0 + m1) / 6.0;
    c = (m1 - m0) / (6.0 * h);
}

std::array<double, 3> CartesianPiece::timingPeaks() const
{
    // A rest-to-rest polynomial's peaks are its order's factors times L / T^m (exact, and all
    // the lines of a cycle use one); other shapes are searched.
    const ProfileSpec &profile = timingProfile();
    if (profile.kind == ProfileKind::Polynomial) {
        const RestPeakFactors &f = PolynomialBasis::instance().restPeaks(profile.order);
        const double perS = 1.0 / durationS();
        return {f.velocity * m_lengthMm * perS, f.acceleration * m_lengthMm * perS * perS,
                f.jerk * m_lengthMm * perS * perS * perS};
    }
    const JointMetrics path = computeJointMetrics(m_timing, 0);
    return {path.velocity.value, path.acceleration.value, path.jerk.value};
}

CartesianPieceBounds CartesianPiece::bounds() const
{
    // Largest |dq/ds|, |d2q/ds2|, |d3q/ds3| over the path [deg/mm^k].
    JointVector d1 = JointVector::Zero();
    JointVector d2 = JointVector::Zero();
    JointVector d3 = JointVector::Zero();
    CartesianPieceBounds out;
    out.lowestDeg = m_nodesDeg.front().cwiseMin(m_nodesDeg.back());
    out.highestDeg = m_nodesDeg.front().cwiseMax(m_nodesDeg.back());
    const double h = m_stepMm;
    for (std::size_t i = 0; i + 1 < m_nodesDeg.size(); ++i) {
        JointVector b;
        JointVector c;
        intervalCoefficients(i, b, c);
        const JointVector &m0 = m_secondDerivatives[i];
        for (int j = 0; j < kJointCount; ++j) {
            // dq/ds = b + m0 x + 3c x^2 on [0, h]: its ends, its vertex, and its roots (where q peaks).
            const auto slope = [&](double x) { return b[j] + x * (m0[j] + 3.0 * c[j] * x); };
            const auto consider = [&](double x) {
                if (!(x > 0.0 && x < h))
                    return;
                d1[j] = std::max(d1[j], std::abs(slope(x)));
                const double q = m_nodesDeg[i][j] + x * (b[j] + x * (0.5 * m0[j] + x * c[j]));
                out.lowestDeg[j] = std::min(out.lowestDeg[j], q);
                out.highestDeg[j] = std::max(out.highestDeg[j], q);
            };
            d1[j] = std::max({d1[j], std::abs(slope(0.0)), std::abs(slope(h))});
            const double A = 3.0 * c[j];
            if (A != 0.0) {
                consider(-m0[j] / (2.0 * A));
                const double discriminant = m0[j] * m0[j] - 4.0 * A * b[j];
                if (discriminant >= 0.0) {
                    consider((-m0[j] + std::sqrt(discriminant)) / (2.0 * A));
                    consider((-m0[j] - std::sqrt(discriminant)) / (2.0 * A));
                }
            } else if (m0[j] != 0.0) {
                consider(-b[j] / m0[j]);
            }
            d2[j] = std::max({d2[j], std::abs(m0[j]), std::abs(m_secondDerivatives[i + 1][j])});
            d3[j] = std::max(d3[j], std::abs(6.0 * c[j]));
        }
    }
    const auto [v, a, jerk] = timingPeaks();
    out.velocityDegS = d1 * v;
    out.accelDegS2 = d2 * (v * v) + d1 * a;
    out.jerkDegS3 = d3 * (v * v * v) + 3.0 * d2 * (v * a) + d1 * jerk;
    return out;
}

CartesianPiece::SplineValue CartesianPiece::splineAt(double sMm) const
{
    const int last = static_cast<int>(m_nodesDeg.size()) - 2;
    const int i = std::clamp(static_cast<int>(std::floor(sMm / m_stepMm)), 0, last);
    const auto u = static_cast<std::size_t>(i);
    const double h = m_stepMm;
    const double x = std::clamp(sMm - i * h, 0.0, h);
    const JointVector &q0 = m_nodesDeg[u];
    const JointVector &m0 = m_secondDerivatives[u];
    JointVector b;
    JointVector cubic;
    intervalCoefficients(u, b, cubic);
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
