#include "compare/comparisonplanner.h"

#include "compare/tipmotion.h"

#include "cycle/planmetrics.h"
#include "cycle/viaplanner.h"
#include "trajectory/planner.h"

#include <cmath>
#include <limits>

namespace spoonbot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

JointSample jointOf(const JointState &state, int joint)
{
    return JointSample{state.q[joint], state.v[joint], state.a[joint], state.j[joint]};
}

//! Chart samples of `at` over [0, durationS].
template <typename At>
void fillSeries(ComparisonCurve &curve, double durationS, const At &at)
{
    for (auto &quantity : curve.series)
        for (auto &points : quantity) {
            points.clear();
            points.reserve(ComparisonPlanner::kChartSamples);
        }
    const int last = ComparisonPlanner::kChartSamples - 1;
    for (int k = 0; k <= last; ++k) {
        const double tS = k == last ? durationS : durationS * k / last;
        const JointState s = at(tS);
        for (int j = 0; j < kJointCount; ++j) {
            curve.series[0][j].append(QPointF(tS, s.q[j]));
            curve.series[1][j].append(QPointF(tS, s.v[j]));
            curve.series[2][j].append(QPointF(tS, s.a[j]));
            curve.series[3][j].append(QPointF(tS, s.j[j]));
        }
    }
}

//! A rate made unbounded by a step (e.g. the parabolic's acceleration at its end) has no
//! finite peak: show it as infinite rather than as the largest finite sample.
void markUnbounded(CurveMetrics &metrics)
{
    for (const LimitViolation &v : metrics.violations) {
        if (!v.unbounded)
            continue;
        CurveJointMetrics &joint = metrics.joints[static_cast<std::size_t>(v.joint)];
        if (v.quantity == LimitQuantity::Velocity)
            joint.peakVelocityDegS = kInf;
        if (v.quantity == LimitQuantity::Acceleration)
            joint.peakAccelDegS2 = kInf;
        if (v.quantity == LimitQuantity::Jerk)
            joint.peakJerkDegS3 = kInf;
    }
}

} // namespace

ComparisonPlanner::ComparisonPlanner(const RobotModel &model) : m_model(model) {}

std::vector<ComparisonCurve> ComparisonPlanner::plan(const ComparisonInput &input) const
{
    std::vector<ComparisonCurve> curves;
    const bool path = !input.viaDeg.empty();
    for (const ProfileSpec &profile : input.profiles)
        curves.push_back(path ? planPath(input, profile) : planSingle(input, profile));
    if (path && input.includeSmooth)
        curves.push_back(planPath(input, std::nullopt));
    return curves;
}

ComparisonCurve ComparisonPlanner::planSingle(const ComparisonInput &input, const ProfileSpec &profile) const
{
    ComparisonCurve curve;
    curve.label = QString::fromStdString(toString(profile));
    curve.profile = profile;

    TrajectoryInput single;
    single.startDeg = input.startDeg;
    single.goalDeg = input.goalDeg;
    single.profile = profile;
    single.boundary = input.boundary;
    single.durationS = input.durationS;
    single.limits = m_model.limits;
    Result<Trajectory> trajectory = planTrajectory(single);
    if (!trajectory) {
        curve.error = trajectory.error();
        return curve;
    }
    const Trajectory &t = trajectory.value();
    curve.plan.append("move", t, true);

    const TrajectoryMetrics metrics = computeMetrics(t);
    for (int j = 0; j < kJointCount; ++j) {
        const JointMetrics &m = metrics.joints[static_cast<std::size_t>(j)];
        curve.metrics.joints[static_cast<std::size_t>(j)] = CurveJointMetrics{
            m.velocity.value, m.velocity.tS, m.acceleration.value, m.jerk.value, m.start, m.middle, m.end};
    }
    curve.metrics.violations = metrics.violations;
    markUnbounded(curve.metrics);
    // The task-space peaks come from the chart samples: 401 over any T samples the move's
    // shape at least as finely as 200 Hz does for T <= 2 s, and the shape scales with T.
    const double durationS = t.durationS();
    TipMotionScanner tip(m_model);
    fillSeries(curve, durationS, [&](double tS) {
        const JointState s = t.at(tS);
        tip.add(s);
        if (!(tS > 0.0 && tS < durationS))
            tip.addHoldStep(curve.plan, tS);
        return s;
    });
    curve.metrics.maxTipSpeedMmS = tip.peaks().maxTipSpeedMmS;
    curve.metrics.maxTiltDeg = tip.peaks().maxTiltDeg;
    curve.metrics.maxSpillAngleDeg = tip.peaks().maxSpillAngleDeg;
    return curve;
}

ComparisonCurve ComparisonPlanner::planPath(const ComparisonInput &input,
                                            const std::optional<ProfileSpec> &profile) const
{
    ComparisonCurve curve;
    curve.profile = profile;
    curve.label = profile ? QString::fromStdString(toString(*profile)) + QStringLiteral(" (stop)")
                          : QStringLiteral("smooth (min-jerk)");

    ViaInput via;
    via.waypointsDeg.push_back(input.startDeg);
    via.waypointsDeg.insert(via.waypointsDeg.end(), input.viaDeg.begin(), input.viaDeg.end());
    via.waypointsDeg.push_back(input.goalDeg);
    via.mode = profile ? ViaMode::Stop : ViaMode::Smooth;
    if (profile)
        via.profile = *profile;
    if (input.durationS) {
        const auto segments = via.waypointsDeg.size() - 1;
        via.durationsS.assign(segments, *input.durationS / static_cast<double>(segments));
    }
    via.limits = m_model.limits;
    via.carrying = true;
    Result<JointPlan> planned = planVia(via);
    if (!planned) {
        curve.error = planned.error();
        return curve;
    }
    curve.plan = std::move(planned).value();
    const JointPlan &p = curve.plan;
    const double durationS = p.durationS();
    const JointState start = p.at(0.0), middle = p.at(durationS / 2.0), end = p.at(durationS);
    const PlanMetrics metrics = computePlanMetrics(p, m_model, kTaskMetricsRateHz);
    for (int j = 0; j < kJointCount; ++j) {
        CurveJointMetrics &m = curve.metrics.joints[static_cast<std::size_t>(j)];
        m.peakVelocityDegS = metrics.peakVelocityDegS[j];
        m.peakAccelDegS2 = metrics.peakAccelDegS2[j];
        m.peakJerkDegS3 = metrics.peakJerkDegS3[j];
        m.start = jointOf(start, j);
        m.middle = jointOf(middle, j);
        m.end = jointOf(end, j);
    }
    curve.metrics.violations = metrics.violations;
    curve.metrics.maxTipSpeedMmS = metrics.maxTipSpeedMmS;
    curve.metrics.maxTiltDeg = metrics.maxTiltDeg;
    curve.metrics.maxSpillAngleDeg = metrics.maxSpillAngleDeg;
    markUnbounded(curve.metrics);
    fillSeries(curve, durationS, [&p](double tS) { return p.at(tS); });
    return curve;
}

} // namespace spoonbot
