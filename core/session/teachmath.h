#pragma once
// What the teach screen computes without widgets: a task-space jog of the spoon (kept
// level) and the checks a pose passes before it is saved into a profile.

#include "common/error.h"
#include "robot/robotmodel.h"
#include "session/userprofile.h"

#include <Eigen/Core>

namespace spoonbot::session {

//! Task-space jog directions, relative to the arm: toward/away along the horizontal line
//! from the base axis to the tip, left/right across it, up/down along base z.
enum class JogDirection { Up, Down, Left, Right, Toward, Away };

//! The base-frame step [mm] of `stepMm` in `direction` for a spoon tip at `tipMm`.
Eigen::Vector3d jogStepMm(JogDirection direction, const Eigen::Vector3d &tipMm, double stepMm);

//! Joint angles [deg] that move the spoon tip by the jog step from `fromDeg`, with the spoon
//! level (pitch 0, or 180 if the handle points back); IK errors name the reason.
Result<JointVector> jogSpoon(const RobotModel &model, const JointVector &fromDeg, JogDirection direction,
                             double stepMm);

//! A profile may take the edited pose if every taught pose is within the joint limits and,
//! once home, mouth and a bowl are taught, the cycle to every taught bowl plans.
VoidResult validateProfile(const RobotModel &model, const UserProfile &profile);

} // namespace spoonbot::session
