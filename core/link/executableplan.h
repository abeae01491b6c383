#pragma once
// What the link can execute: anything with a duration, a joint state at every instant and
// a phase name. Single-segment trajectories and multi-segment feeding cycles both become
// one. No Qt.

#include "common/types.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace spoonbot {

class Trajectory;

struct ExecutablePlan
{
    double durationS = 0.0;                        //!< [s] > 0
    std::function<JointState(double tS)> at;       //!< state at tS [s], 0 <= tS <= durationS
    std::function<std::string(double tS)> phaseAt; //!< e.g. "approach"; may be empty
};

//! A single-segment trajectory as a plan with one phase named `phase`.
ExecutablePlan toExecutablePlan(const Trajectory &trajectory, const std::string &phase = "move");

//! A copy of any plan with durationS(), at(tS) and phaseAt(tS) (e.g. a feeding cycle's
//! JointPlan), shared by the closures so the plan outlives its caller.
template <typename Plan>
ExecutablePlan sharedExecutablePlan(const Plan &plan)
{
    auto shared = std::make_shared<const Plan>(plan);
    return ExecutablePlan{plan.durationS(), [shared](double tS) { return shared->at(tS); },
                          [shared](double tS) { return shared->phaseAt(tS); }};
}

//! Positions at k · periodS for k = 0, 1, ... while k · periodS < durationS, then the
//! position at durationS itself [deg]: setpoint k is played at servo tick k.
std::vector<JointVector> samplePositions(const ExecutablePlan &plan, double periodS);

//! Time of setpoint `index` [s]: min(index · periodS, durationS).
double setpointTimeS(const ExecutablePlan &plan, double periodS, std::size_t index);

} // namespace spoonbot
