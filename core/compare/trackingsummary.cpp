#include "compare/trackingsummary.h"

#include "cycle/planmetrics.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

TrackingSummary summarizeTracking(const JointPlan &plan, const QVector<MeasuredSample> &samples)
{
    TrackingSummary summary;
    summary.samples = static_cast<int>(samples.size());
    for (const MeasuredSample &s : samples) {
        const JointVector plannedDeg = plan.at(s.tS).q;
        summary.durationS = std::max(summary.durationS, s.tS);
        summary.maxSetpointErrorDeg = summary.maxSetpointErrorDeg.cwiseMax((s.setpointDeg - plannedDeg).cwiseAbs());
        if (s.actualDeg) {
            const JointVector error = (*s.actualDeg - plannedDeg).cwiseAbs();
            summary.maxActualErrorDeg = summary.maxActualErrorDeg ? summary.maxActualErrorDeg->cwiseMax(error) : error;
        }
        const double magnitude = std::hypot(s.accelMS2[0], s.accelMS2[1], s.accelMS2[2]);
        if (magnitude > 0.0)
            summary.maxAccelDeviationMS2 = std::max(summary.maxAccelDeviationMS2, std::abs(magnitude - kGravityMS2));
    }
    return summary;
}

} // namespace spoonbot
