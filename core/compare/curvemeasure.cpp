#include "compare/curvemeasure.h"

#include "compare/tipmotion.h"

#include <algorithm>
#include <limits>

namespace spoonbot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

JointSample jointOf(const JointState &state, int joint)
{
    return JointSample{state.q[joint], state.v[joint], state.a[joint], state.j[joint]};
}

//! Series at `timesS`, calling `visit(tS, state)` on each sample.
template <typename Visit>
void fillSeries(ComparisonCurve &curve, const std::vector<double> &timesS, const Visit &visit)
{
    for (auto &quantity : curve.series)
        for (auto &points : quantity) {
            points.clear();
            points.reserve(static_cast<qsizetype>(timesS.size()));
        }
    for (const double tS : timesS) {
        const JointState s = profileAt(curve.plan, tS);
        visit(tS, s);
        for (int j = 0; j < kJointCount; ++j) {
            curve.series[0][j].append(QPointF(tS, s.q[j]));
            curve.series[1][j].append(QPointF(tS, s.v[j]));
            curve.series[2][j].append(QPointF(tS, s.a[j]));
            curve.series[3][j].append(QPointF(tS, s.j[j]));
        }
    }
}

//! A rate made unbounded by a step (e.g. the parabolic's acceleration at its end) has no
//! finite peak: it is infinite rather than the largest finite sample.
void markUnbounded(CurveMetrics &metrics)
{
    for (const LimitViolation &v : metrics.violations) {
        if (!v.unbounded)
            continue;
        CurveJointMetrics &joint = metrics.joints[static_cast<std::size_t>(v.joint)];
        if (v.quantity == Quantity::Velocity)
            joint.peakVelocityDegS = kInf;
        if (v.quantity == Quantity::Acceleration)
            joint.peakAccelDegS2 = kInf;
        if (v.quantity == Quantity::Jerk)
            joint.peakJerkDegS3 = kInf;
    }
}

} // namespace

std::vector<double> evenTimes(double durationS, int count)
{
    std::vector<double> times;
    const int last = std::max(count, 2) - 1;
    for (int k = 0; k <= last; ++k)
        times.push_back(k == last ? durationS : durationS * k / last);
    return times;
}

JointState profileAt(const JointPlan &plan, double tS)
{
    if (plan.empty())
        return JointState{};
    const PlanSegment &segment = plan.segments()[static_cast<std::size_t>(plan.segmentIndexAt(tS))];
    return motionAt(segment.motion, std::clamp(tS - segment.startS, 0.0, segment.durationS));
}

ComparisonCurve measureTrajectory(const Trajectory &trajectory, const RobotModel &model)
{
    ComparisonCurve curve;
    curve.profile = trajectory.input().profile;
    curve.label = QString::fromStdString(toString(*curve.profile));
    curve.note = QString::fromStdString(freeEndCondition(*curve.profile));
    curve.plan.append("move", trajectory, true);

    const TrajectoryMetrics metrics = computeMetrics(trajectory);
    for (int j = 0; j < kJointCount; ++j) {
        const JointMetrics &m = metrics.joints[static_cast<std::size_t>(j)];
        curve.metrics.joints[static_cast<std::size_t>(j)] = CurveJointMetrics{
            m.velocity.value, m.velocity.tS, m.acceleration.value, m.jerk.value, m.start, m.middle, m.end};
    }
    curve.metrics.violations = metrics.violations;
    markUnbounded(curve.metrics);
    // The task-space peaks come from the chart samples: 401 over any T samples the move's
    // shape at least as finely as 200 Hz does for T <= 2 s, and the shape scales with T.
    const double durationS = trajectory.durationS();
    TipMotionScanner tip(model);
    fillSeries(curve, evenTimes(durationS, kChartSamples), [&](double tS, const JointState &s) {
        tip.add(s);
        if (!(tS > 0.0 && tS < durationS))
            tip.addHoldStep(curve.plan, tS);
    });
    curve.metrics.maxTipSpeedMmS = tip.peaks().maxTipSpeedMmS;
    curve.metrics.maxTiltDeg = tip.peaks().maxTiltDeg;
    curve.metrics.maxSpillAngleDeg = tip.peaks().maxSpillAngleDeg;
    return curve;
}

ComparisonCurve measurePlan(const QString &label, JointPlan plan, const RobotModel &model, double taskRateHz)
{
    ComparisonCurve curve;
    curve.label = label;
    curve.plan = std::move(plan);
    const JointPlan &p = curve.plan;
    const double durationS = p.durationS();
    const JointState start = p.at(0.0), middle = p.at(durationS / 2.0), end = p.at(durationS);
    const PlanMetrics metrics = computePlanMetrics(p, model, taskRateHz);
    for (int j = 0; j < kJointCount; ++j) {
        CurveJointMetrics &m = curve.metrics.joints[static_cast<std::size_t>(j)];
        m.peakVelocityDegS = metrics.peakVelocityDegS[j];
        m.peakAccelDegS2 = metrics.peakAccelDegS2[j];
        m.peakJerkDegS3 = metrics.peakJerkDegS3[j];
        m.start = jointOf(start, j);
        m.middle = jointOf(middle, j);
        m.end = jointOf(end, j);
    }
    CurveMetrics &c = curve.metrics;
    c.violations = metrics.violations;
    c.maxTipSpeedMmS = metrics.maxTipSpeedMmS;
    c.maxTipAccelMmS2 = metrics.maxTipAccelMmS2;
    c.maxTiltDeg = metrics.maxTiltDeg;
    c.maxSpillAngleDeg = metrics.maxSpillAngleDeg;
    c.maxVelocityJumpDegS = metrics.maxVelocityJumpDegS;
    c.maxAccelJumpDegS2 = metrics.maxAccelJumpDegS2;
    c.phases = metrics.phases;
    markUnbounded(c);
    fillSeries(curve, evenTimes(durationS, kChartSamples), [](double, const JointState &) {});
    return curve;
}

JointMask movingJoints(const std::vector<ComparisonCurve> &curves)
{
    JointMask mask{};
    for (const ComparisonCurve &curve : curves)
        for (std::size_t j = 0; j < mask.size(); ++j) {
            const CurveJointMetrics &m = curve.metrics.joints[j];
            mask[j] = mask[j] || m.peakVelocityDegS > 0.0 || m.start.qDeg != m.end.qDeg;
        }
    return mask;
}

void resampleCurve(ComparisonCurve &curve, const std::vector<double> &timesS)
{
    fillSeries(curve, timesS, [](double, const JointState &) {});
}

} // namespace spoonbot
