#pragma once
// Measured versus planned after a run: how far the firmware's setpoints and the measured
// angles strayed from the plan, and how hard the IMU says the spoon was shaken.

#include "compare/measuredsample.h"
#include "cycle/jointplan.h"

#include <QVector>

#include <optional>

namespace spoonbot {

struct TrackingSummary
{
    int samples = 0;
    double durationS = 0.0;                                //!< [s] last sample time
    JointVector maxSetpointErrorDeg = JointVector::Zero(); //!< [deg] max |setpoint - plan| per joint
    std::optional<JointVector> maxActualErrorDeg;          //!< [deg] max |actual - plan| per joint, if measured
    //! [m/s^2] largest deviation of the IMU specific force magnitude from 1 g (0 = perfectly still).
    double maxAccelDeviationMS2 = 0.0;
};

TrackingSummary summarizeTracking(const JointPlan &plan, const QVector<MeasuredSample> &samples);

} // namespace spoonbot
