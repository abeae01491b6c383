#pragma once
// One planned curve of a comparison: its plan, what it does per joint, and the chart
// samples ready for QLineSeries::replace().

#include "common/error.h"
#include "common/quantity.h"
#include "cycle/jointplan.h"
#include "cycle/planmetrics.h"
#include "trajectory/metrics.h"
#include "trajectory/profilespec.h"

#include <QList>
#include <QPointF>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace spoonbot {

//! Which joints (0-based) an output lists or a chart shows.
using JointMask = std::array<bool, kJointCount>;
inline constexpr JointMask kAllJoints{true, true, true, true, true};


struct CurveJointMetrics
{
    double peakVelocityDegS = 0.0; //!< [deg/s] largest |v|
    double peakVelocityTS = 0.0;   //!< [s] where
    double peakAccelDegS2 = 0.0;   //!< [deg/s^2] largest |a|; inf if a step in v makes it unbounded
    double peakJerkDegS3 = 0.0;    //!< [deg/s^3] largest |j|; inf if unbounded
    JointSample start;             //!< at t = 0
    JointSample middle;            //!< at t = T / 2
    JointSample end;               //!< at t = T (the profile's own end value, e.g. the paper's parabolic)
};

struct CurveMetrics
{
    std::array<CurveJointMetrics, kJointCount> joints{};
    std::vector<LimitViolation> violations; //!< every joint limit the curve breaks
    double maxTipSpeedMmS = 0.0;            //!< [mm/s]
    double maxTipAccelMmS2 = 0.0;           //!< [mm/s^2] multi-segment plans only (0 for one move)
    double maxTiltDeg = 0.0;                //!< [deg] spoon up-normal from vertical, whole move
    double maxSpillAngleDeg = 0.0;          //!< [deg] up-normal from the specific force, whole move
    double maxVelocityJumpDegS = 0.0;       //!< [deg/s] largest step of a joint velocity at a join
    double maxAccelJumpDegS2 = 0.0;         //!< [deg/s^2] largest step of a joint acceleration at a join
    std::vector<PhaseMetrics> phases;       //!< per phase, multi-segment plans only
};

struct ComparisonCurve
{
    QString label;                      //!< "septic", "smooth (min-jerk)"
    std::optional<ProfileSpec> profile; //!< empty for the smooth via spline
    std::optional<Error> error;         //!< why it could not be planned (then nothing else is set)
    QString note;                       //!< e.g. "poly:2 leaves the end velocity free"
    JointPlan plan;                     //!< the executable plan
    CurveMetrics metrics;
    //! [quantity][joint] → (t [s], value [deg, deg/s, deg/s^2, deg/s^3]): the chart's samples,
    //! or the instants a command-line user asked for (resampleCurve).
    std::array<std::array<QList<QPointF>, kJointCount>, kQuantityCount> series;

    bool ok() const { return !error.has_value(); }
};

} // namespace spoonbot
