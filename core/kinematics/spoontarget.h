#pragma once
// Input and diagnostics of the spoon inverse kinematics.

#include <Eigen/Core>

namespace spoonbot {

//! Where the spoon should be: tip position and handle pitch (see SpoonPose::pitchDeg).
struct SpoonTarget
{
    Eigen::Vector3d tipMm = Eigen::Vector3d::Zero(); //!< [mm] base frame, z up
    double pitchDeg = 0.0;                           //!< [deg] handle above horizontal, outward
};

//! What the last solve did, for status lines and plots.
struct IkDiagnostics
{
    int branches = 0;        //!< [count] (joint-1 choice, elbow) pairs searched
    int evaluations = 0;     //!< [count] closed-form chain evaluations, samples + refinement
    int iterations = 0;      //!< [count] of those spent in root refinement
    double cost = 0.0;       //!< [1] weighted squared distance of the answer to the seed
    double residualMm = 0.0; //!< [mm] |FK(answer) - target| of the tip
    double residualPitchDeg = 0.0; //!< [deg] |FK(answer) - target| of the pitch
};

} // namespace spoonbot
