#include "link/executableplan.h"

#include "trajectory/trajectory.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

ExecutablePlan toExecutablePlan(const Trajectory &trajectory, const std::string &phase)
{
    ExecutablePlan plan;
    plan.durationS = trajectory.durationS();
    plan.at = [trajectory](double tS) { return trajectory.at(tS); };
    plan.phaseAt = [phase](double) { return phase; };
    return plan;
}

std::vector<JointVector> samplePositions(const ExecutablePlan &plan, double periodS)
{
    // The last regular sample is the one strictly before the end; the end follows it.
    const double ticks = plan.durationS / periodS;
    const auto regular = static_cast<std::size_t>(std::max(0.0, std::ceil(ticks - 1e-9)));
    std::vector<JointVector> positions;
    positions.reserve(regular + 1);
    for (std::size_t k = 0; k <= regular; ++k)
        positions.push_back(plan.at(setpointTimeS(plan, periodS, k)).q);
    return positions;
}

double setpointTimeS(const ExecutablePlan &plan, double periodS, std::size_t index)
{
    return std::min(static_cast<double>(index) * periodS, plan.durationS);
}

} // namespace spoonbot
