#include "trajectory/trajectory.h"

#include "common/numberformat.h"

#include <cmath>

namespace spoonbot {

namespace {

//! Boundary rows b of A c = b in normalised time: derivative m scales by T^m.
CoefficientMatrix boundaryRows(const TrajectoryInput &in, double durationS)
{
    const int order = in.profile.order;
    const int startCount = startConditionCount(order);
    CoefficientMatrix b(order + 1, kJointCount);
    double scale = 1.0;
    for (int m = 0; m < startCount; ++m, scale *= durationS)
        b.row(m) = (m == 0 ? in.startDeg : JointVector(in.boundary.start(m) * scale)).transpose();
    scale = 1.0;
    for (int m = 0; m < endConditionCount(order); ++m, scale *= durationS)
        b.row(startCount + m) = (m == 0 ? in.goalDeg : JointVector(in.boundary.end(m) * scale)).transpose();
    return b;
}

} // namespace

Trajectory::Trajectory(const TrajectoryInput &input, double durationS, const JerkShape &shape)
    : m_input(input), m_durationS(durationS), m_deltaDeg(input.goalDeg - input.startDeg), m_shape(shape)
{
    if (input.profile.kind == ProfileKind::Polynomial) {
        const BasisMatrix &inverse = PolynomialBasis::instance().inverse(input.profile.order);
        m_coefficients.noalias() = inverse.lazyProduct(boundaryRows(input, durationS));
    }
}

Trajectory::Trajectory(const TrajectoryInput &input, const OtgTrajectory &profiles)
    : m_input(input), m_durationS(profiles.durationS()), m_deltaDeg(input.goalDeg - input.startDeg), m_profiles(profiles)
{
}

PolynomialValue<double> Trajectory::shapeAt(double tau) const
{
    if (m_input.profile.kind == ProfileKind::Cycloidal) {
        const double w = 2.0 * kPi;
        const double c = std::cos(w * tau);
        const double s = std::sin(w * tau);
        return PolynomialValue<double>{tau - s / w, 1.0 - c, w * s, w * w * c};
    }
    return m_shape.at(tau);
}

JointState Trajectory::at(double tS) const
{
    JointState state;
    if (!(tS >= 0.0)) {
        state.q = m_input.startDeg;
        return state;
    }
    if (tS > m_durationS) {
        state.q = m_input.goalDeg;
        return state;
    }
    if (m_profiles)
        return m_profiles->at(tS);
    if (m_input.profile.kind == ProfileKind::Polynomial) {
        const double du = 2.0 / m_durationS; // du/dt
        const auto row = [&](int k) { return Eigen::Map<const JointVector>(m_coefficients.data() + k * kJointCount); };
        const PolynomialValue<JointVector> p =
            evaluatePolynomial<JointVector>(row, m_input.profile.order, du * tS - 1.0, JointVector::Zero());
        state.q = p.p;
        state.v = p.d1 * du;
        state.a = p.d2 * (du * du);
        state.j = p.d3 * (du * du * du);
        return state;
    }
    const double invT = 1.0 / m_durationS;
    const PolynomialValue<double> s = shapeAt(tS * invT);
    state.q = m_input.startDeg + m_deltaDeg * s.p;
    state.v = m_deltaDeg * (s.d1 * invT);
    state.a = m_deltaDeg * (s.d2 * invT * invT);
    state.j = m_deltaDeg * (s.d3 * invT * invT * invT);
    return state;
}

JointSample Trajectory::jointAt(int joint, double tS) const
{
    if (!(tS >= 0.0))
        return JointSample{m_input.startDeg[joint], 0.0, 0.0, 0.0};
    if (tS > m_durationS)
        return JointSample{m_input.goalDeg[joint], 0.0, 0.0, 0.0};
    if (m_profiles) {
        const JerkProfile &p = m_profiles->joint(joint);
        const JerkState s = p.at(tS);
        return JointSample{s.positionDeg, s.velocityDegS, s.accelDegS2, p.jerkAt(tS)};
    }
    if (m_input.profile.kind == ProfileKind::Polynomial) {
        const double du = 2.0 / m_durationS; // du/dt
        const auto row = [&](int k) { return m_coefficients(k, joint); };
        const PolynomialValue<double> p = evaluatePolynomial<double>(row, m_input.profile.order, du * tS - 1.0, 0.0);
        return JointSample{p.p, p.d1 * du, p.d2 * du * du, p.d3 * du * du * du};
    }
    const double invT = 1.0 / m_durationS;
    const PolynomialValue<double> s = shapeAt(tS * invT);
    const double delta = m_deltaDeg[joint];
    return JointSample{m_input.startDeg[joint] + delta * s.p, delta * s.d1 * invT, delta * s.d2 * invT * invT,
                       delta * s.d3 * invT * invT * invT};
}

Result<std::vector<TimedJointState>> Trajectory::sample(double rateHz) const
{
    const double count = std::isfinite(rateHz) && rateHz > 0.0 ? std::floor(m_durationS * rateHz) + 2.0 : INFINITY;
    if (!(count <= static_cast<double>(kMaxSamples))) {
        return Error{ErrorCode::InvalidArgument,
                     "sample rate is " + formatNumber(rateHz, 6) + " Hz; must be > 0 and give at most "
                         + std::to_string(kMaxSamples) + " samples over " + formatNumber(m_durationS, 6) + " s",
                     -1};
    }
    std::vector<TimedJointState> samples;
    samples.reserve(static_cast<std::size_t>(count));
    const double periodS = 1.0 / rateHz;
    // Closer than a microsecond to T, the sample at T replaces the regular one.
    constexpr double kMergeS = 1e-6;
    for (std::size_t k = 0;; ++k) {
        const double tS = static_cast<double>(k) * periodS;
        if (tS > m_durationS - kMergeS)
            break;
        samples.push_back(TimedJointState{tS, at(tS)});
    }
    samples.push_back(TimedJointState{m_durationS, at(m_durationS)});
    return samples;
}

std::vector<TimedJointState> Trajectory::sampleAt(const std::vector<double> &timesS) const
{
    std::vector<TimedJointState> samples;
    samples.reserve(timesS.size());
    for (const double tS : timesS)
        samples.push_back(TimedJointState{tS, at(tS)});
    return samples;
}

Result<std::vector<double>> Trajectory::coefficients(int joint) const
{
    if (m_input.profile.kind != ProfileKind::Polynomial) {
        return Error{ErrorCode::InvalidArgument,
                     "profile " + toString(m_input.profile) + " has no polynomial coefficients", -1};
    }
    if (joint < 0 || joint >= kJointCount) {
        return Error{ErrorCode::InvalidArgument,
                     "joint " + std::to_string(joint + 1) + " does not exist; joints are 1.."
                         + std::to_string(kJointCount),
                     joint};
    }
    // q = sum_k c_k (alpha t - 1)^k with alpha = 2 / T, expanded binomially in long double.
    const int n = m_input.profile.order;
    const long double alpha = 2.0L / static_cast<long double>(m_durationS);
    std::vector<double> perSecond(static_cast<std::size_t>(n + 1));
    long double alphaPower = 1.0L;
    for (int power = 0; power <= n; ++power, alphaPower *= alpha) {
        long double sum = 0.0L;
        long double binomial = 1.0L; // C(k, power), from k = power up
        for (int k = power; k <= n; ++k) {
            const long double sign = (k - power) % 2 == 0 ? 1.0L : -1.0L;
            sum += sign * binomial * static_cast<long double>(m_coefficients(k, joint));
            binomial = binomial * static_cast<long double>(k + 1) / static_cast<long double>(k + 1 - power);
        }
        perSecond[static_cast<std::size_t>(power)] = static_cast<double>(sum * alphaPower);
    }
    return perSecond;
}

} // namespace spoonbot
