#pragma once
// The pitch chain of joints 2-5 seen in the arm's vertical plane (frame 1 x-y), with its one
// redundant degree of freedom parameterised by lambda, the absolute angle of link a4
// (joint 4's link). For a fixed lambda the rest is the closed-form two-link solution.

#include <array>

namespace spoonbot {

//! Joints 2..5 (index 0..3 here). Angles [rad], lengths [mm].
struct PlanarChain
{
    std::array<double, 4> linkMm{};    //!< [mm] a2..a5
    std::array<double, 4> offsetRad{}; //!< [rad] DH theta offsets
    std::array<double, 4> minRad{};    //!< [rad]
    std::array<double, 4> maxRad{};    //!< [rad]
    std::array<double, 4> weight{};    //!< [1/rad^2] seed-distance weight, 1/range^2
};

//! One choice of joint 1 turned into a planar problem.
struct PlanarGoal
{
    double wristXMm = 0.0;  //!< [mm] frame-4 origin (start of link a5) in frame 1
    double wristYMm = 0.0;  //!< [mm]
    double phi5Rad = 0.0;   //!< [rad] absolute angle of link a5 in frame 1
    std::array<double, 4> seedRad{}; //!< [rad] joints 2..5 the cost pulls toward
};

//! The chain at one lambda and one elbow branch.
struct PlanarSample
{
    double lambdaRad = 0.0;         //!< [rad] absolute angle of link a4
    std::array<double, 4> qRad{};   //!< [rad] joints 2..5, wrapped into [min, min + 2pi)
    double marginRad = 0.0;         //!< [rad] distance to the nearest limit of joints 2-4; < 0 outside
    int limitingJoint = 0;          //!< 0..2: which of joints 2-4 sets marginRad
    double dMargin = 0.0;           //!< d marginRad / d lambda (of the limiting joint's side)
    double cost = 0.0;              //!< sum of weight * (q - seed)^2 over joints 2..5
    double dCost = 0.0;             //!< d cost / d lambda; NaN at the two-link singularity
    bool feasible() const { return marginRad >= 0.0; }
};

//! Solves joints 2..5 at lambda for elbow +1 and -1. lambda must lie in the joint-5 window
//! and in two-link reach (joint 5 is clamped to its limits, the reach to its boundary).
std::array<PlanarSample, 2> evaluatePlanar(const PlanarChain &chain, const PlanarGoal &goal, double lambdaRad);
//! The same for one elbow branch (+1 or -1).
PlanarSample evaluatePlanar(const PlanarChain &chain, const PlanarGoal &goal, double lambdaRad, int elbow);

//! x wrapped into [lo, lo + 2pi).
double wrapFrom(double x, double lo);

} // namespace spoonbot
