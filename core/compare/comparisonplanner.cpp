#include "compare/comparisonplanner.h"

#include "compare/curvemeasure.h"

#include "cycle/viaplanner.h"
#include "trajectory/planner.h"

namespace spoonbot {
namespace {

ComparisonCurve failedCurve(const QString &label, const std::optional<ProfileSpec> &profile, const Error &error)
{
    ComparisonCurve curve;
    curve.label = label;
    curve.profile = profile;
    curve.error = error;
    return curve;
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
    TrajectoryInput single;
    single.startDeg = input.startDeg;
    single.goalDeg = input.goalDeg;
    single.profile = profile;
    single.boundary = input.boundary;
    single.durationS = input.durationS;
    single.limits = m_model.limits;
    Result<Trajectory> trajectory = planTrajectory(single);
    if (!trajectory)
        return failedCurve(QString::fromStdString(toString(profile)), profile, trajectory.error());
    return measureTrajectory(trajectory.value(), m_model);
}

ComparisonCurve ComparisonPlanner::planPath(const ComparisonInput &input,
                                            const std::optional<ProfileSpec> &profile) const
{
    const QString label = profile ? QString::fromStdString(toString(*profile)) + QStringLiteral(" (stop)")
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
    if (!planned)
        return failedCurve(label, profile, planned.error());
    ComparisonCurve curve = measurePlan(label, std::move(planned).value(), m_model, kTaskMetricsRateHz);
    curve.profile = profile;
    return curve;
}

} // namespace spoonbot
