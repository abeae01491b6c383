#pragma once
// Plans every curve of a comparison and measures it: joint peaks and values at 0 / T/2 / T,
// limit violations, tip speed, spoon tilt and spill angle, plus chart samples.

#include "compare/comparisoncurve.h"
#include "compare/comparisoninput.h"
#include "compare/curvemeasure.h"
#include "robot/robotmodel.h"

#include <vector>

namespace spoonbot {

class ComparisonPlanner
{
public:
    explicit ComparisonPlanner(const RobotModel &model);

    //! One curve per profile (stop mode on a via path), then the smooth spline if asked;
    //! a curve that cannot be planned carries its error and no samples.
    std::vector<ComparisonCurve> plan(const ComparisonInput &input) const;

    //! Chart samples per curve over [0, T] [count] (curvemeasure.h).
    static constexpr int kChartSamples = spoonbot::kChartSamples;
    //! Sampling of tip speed, tilt and spill on a via path [Hz]: interactive, peaks within
    //! ~1 %. A single move takes them at its chart samples instead (compare/tipmotion.h).
    static constexpr double kTaskMetricsRateHz = 200.0;

private:
    ComparisonCurve planSingle(const ComparisonInput &input, const ProfileSpec &profile) const;
    ComparisonCurve planPath(const ComparisonInput &input, const std::optional<ProfileSpec> &profile) const;

    RobotModel m_model;
};

} // namespace spoonbot
