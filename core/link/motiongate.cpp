#include "link/motiongate.h"

#include "link/fixedpoint.h"

#include <cmath>
#include <sstream>
#include <string>

namespace spoonbot {

namespace {

//! Samples of rest added before and after the plan: enough for the jerk's third difference.
constexpr int kRestSamples = 3;

struct Rate
{
    const char *name;
    const char *unit;
    double JointLimits::*limit;
};

// The finite differences of order 1, 2, 3 over the played stream.
constexpr Rate kRates[] = {
    {"velocity", "deg/s", &JointLimits::maxVelocityDegS},
    {"acceleration", "deg/s^2", &JointLimits::maxAccelDegS2},
    {"jerk", "deg/s^3", &JointLimits::maxJerkDegS3},
};

Error refuse(ErrorCode code, int joint, const std::string &what)
{
    return Error{code, "joint " + std::to_string(joint + 1) + " " + what, joint};
}

//! order-th backward difference of `stream` at `i` for `joint`, divided by periodS^order.
double difference(const std::vector<JointVector> &stream, std::size_t i, int order, int joint, double periodS)
{
    static constexpr double kBinomial[3][4] = {{1, -1, 0, 0}, {1, -2, 1, 0}, {1, -3, 3, -1}};
    double sum = 0.0;
    for (int k = 0; k <= order; ++k)
        sum += kBinomial[order - 1][k] * stream[i - static_cast<std::size_t>(k)][joint];
    return sum / std::pow(periodS, order);
}

VoidResult checkPositions(const std::vector<JointVector> &positions, const MotionGate &gate)
{
    for (std::size_t k = 0; k < positions.size(); ++k) {
        for (int j = 0; j < kJointCount; ++j) {
            const double q = positions[k][j];
            const JointLimits &limit = gate.limits[static_cast<std::size_t>(j)];
            std::ostringstream text;
            text << "at t = " << static_cast<double>(k) * gate.periodS << " s: ";
            if (!std::isfinite(q))
                return refuse(ErrorCode::InvalidArgument, j, text.str() + "the position is not a number");
            if (q < limit.minDeg - kPlanPositionToleranceDeg || q > limit.maxDeg + kPlanPositionToleranceDeg
                || !fitsCdeg(q)) {
                text << "position " << q << " deg is outside " << limit.minDeg << ".." << limit.maxDeg << " deg";
                return refuse(ErrorCode::JointLimit, j, text.str());
            }
        }
    }
    return Done{};
}

VoidResult checkStart(const JointVector &firstDeg, const MotionGate &gate)
{
    for (int j = 0; j < kJointCount; ++j) {
        if (std::abs(firstDeg[j] - (*gate.holdingDeg)[j]) <= gate.startToleranceDeg)
            continue;
        std::ostringstream text;
        text << "starts at " << firstDeg[j] << " deg but the arm holds " << (*gate.holdingDeg)[j]
             << " deg; a plan must start within " << gate.startToleranceDeg << " deg of where the arm is";
        return refuse(ErrorCode::Infeasible, j, text.str());
    }
    return Done{};
}

//! The rates over rest · plan · rest; `planSamples` of the stream are the plan's own.
VoidResult checkRates(const std::vector<JointVector> &stream, std::size_t planSamples, const MotionGate &gate)
{
    for (std::size_t i = 1; i < stream.size(); ++i) {
        for (int order = 1; order <= 3 && static_cast<std::size_t>(order) <= i; ++order) {
            const Rate &rate = kRates[order - 1];
            for (int j = 0; j < kJointCount; ++j) {
                const double value = difference(stream, i, order, j, gate.periodS);
                const double limit = gate.limits[static_cast<std::size_t>(j)].*rate.limit;
                if (std::abs(value) <= limit * (1.0 + kPlanRateTolerance))
                    continue;
                std::ostringstream text;
                const bool fromHold = i - static_cast<std::size_t>(order) < kRestSamples;
                const bool afterEnd = i >= kRestSamples + planSamples;
                if (afterEnd)
                    text << "after the last setpoint, where the arm stops: ";
                else if (fromHold)
                    text << "in its first step from rest: ";
                else
                    text << "at t = " << static_cast<double>(i - kRestSamples) * gate.periodS << " s: ";
                text << rate.name << ' ' << std::abs(value) << ' ' << rate.unit << " exceeds the limit " << limit
                     << ' ' << rate.unit;
                if (afterEnd)
                    text << "; a plan must end at rest";
                return refuse(ErrorCode::JointLimit, j, text.str());
            }
        }
    }
    return Done{};
}

} // namespace

Result<std::vector<JointVector>> passGate(const ExecutablePlan &plan, const MotionGate &gate)
{
    if (!plan.at || !std::isfinite(plan.durationS) || plan.durationS < gate.periodS) {
        std::ostringstream text;
        text << "the plan takes " << plan.durationS << " s; a plan must last at least one servo period ("
             << gate.periodS << " s)";
        return Error{ErrorCode::InvalidArgument, text.str(), -1};
    }
    std::vector<JointVector> positions = samplePositions(plan, gate.periodS);
    if (positions.size() > gate.maxSetpoints) {
        std::ostringstream text;
        text << "the plan of " << plan.durationS << " s has " << positions.size()
             << " setpoints; one stream holds at most " << gate.maxSetpoints << " ("
             << static_cast<double>(gate.maxSetpoints) * gate.periodS << " s)";
        return Error{ErrorCode::InvalidArgument, text.str(), -1};
    }
    if (VoidResult s = checkPositions(positions, gate); !s)
        return s.error();
    if (gate.holdingDeg) {
        if (VoidResult s = checkStart(positions.front(), gate); !s)
            return s.error();
    }
    std::vector<JointVector> stream(kRestSamples, gate.holdingDeg.value_or(positions.front()));
    stream.insert(stream.end(), positions.begin(), positions.end());
    stream.insert(stream.end(), kRestSamples, positions.back());
    if (VoidResult s = checkRates(stream, positions.size(), gate); !s)
        return s.error();
    return positions;
}

} // namespace spoonbot
