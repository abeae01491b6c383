#pragma once
// The feeding cycle: one call turns the taught poses into the whole motion of one press of
// Feed, with named phases:
//   to_bowl (joints) → dip (line down) → scoop (line along the spoon's heading) → lift
//   (line up) → transit (joints) → approach (line, slow, along the spoon's heading into the
//   mouth) → dwell → retreat (the approach line backwards) → return (joints, to home).
//
// Level by construction: the bowl and mouth poses keep their taught tip positions, but the
// planner solves them again with IK at pitch 0 (or 180, whichever is nearer the taught
// pitch), so every waypoint from above the bowl to the mouth is level. The lines hold that
// pitch; the joint-space transit between two level waypoints stays level too, because the
// spoon pitch of this arm is a fixed linear function of joints 2-5 and every joint leg
// (spline or synchronised profile) interpolates the joints linearly in their data. The
// metrics verify it (planmetrics.h).
//
// With dwellS == 0 the plan ends at the mouth and the retreat is a second plan, to run when
// the user presses Done.

#include "common/error.h"
#include "cycle/cartesianline.h"
#include "cycle/cycleinput.h"
#include "cycle/cyclephase.h"
#include "cycle/jointplan.h"
#include "kinematics/jacobiansolverdh.h"
#include "robot/robotmodel.h"

#include <optional>

namespace spoonbot {

struct FeedingPlan
{
    JointPlan plan; //!< home → mouth, and with a dwell also dwell, retreat and return
    //! dwellS == 0: retreat and return, run after the user's explicit continue.
    std::optional<JointPlan> afterContinue;
};

//! Phases whose spoon carries food (tilt and spill matter): lift, transit, approach, dwell.
bool isCarryingPhase(const std::string &phase);

//! Where a stop in a phase leaves the spoon, for the way back.
enum class StopPlace {
    Free,       //!< to_home, to_bowl, transit, return: in free space
    InBowl,     //!< dip, scoop, lift: in the food
    OnApproach, //!< approach, dwell, retreat: on the approach line or at the mouth
};
StopPlace stopPlaceOf(const std::string &phase);

class FeedingCyclePlanner
{
public:
    explicit FeedingCyclePlanner(const RobotModel &model);

    //! Validates, then plans; errors name the phase or pose and the reason.
    Result<FeedingPlan> plan(const FeedingPoses &poses, const CycleParameters &parameters);

    //! The way home after a stop at `fromDeg` [deg] in `place`: first out the way the spoon
    //! came, slowly (approach limits) — straight up to the height above the bowl ("lift"), or
    //! back along the approach line to its start ("retreat") — then the joint leg home
    //! ("return"). From Free only that leg. Checked like plan().
    Result<JointPlan> planBack(const FeedingPoses &poses, const CycleParameters &parameters,
                               const JointVector &fromDeg, StopPlace place);

private:
    //! The cycle's poses solved: home, above the bowl (level), the mouth and the approach start.
    struct Targets
    {
        JointVector homeDeg = JointVector::Zero();          //!< [deg]
        JointVector aboveDeg = JointVector::Zero();         //!< [deg] level, start of the dip
        JointVector approachStartDeg = JointVector::Zero(); //!< [deg]
        SpoonPose mouthPose;                                //!< level
        Eigen::Vector3d approachMm = Eigen::Vector3d::Zero(); //!< [mm] tip at the approach start
    };
    //! Validates and scales the joint limits for `parameters`.
    VoidResult prepare(const FeedingPoses &poses, const CycleParameters &parameters);
    Result<Targets> targets(const FeedingPoses &poses, const CycleParameters &parameters);
    Result<JointVector> resolve(const TaughtPose &pose, const char *name, const JointVector &seedDeg);
    Result<JointVector> level(const JointVector &taughtDeg, const char *name);
    VoidResult line(JointPlan &plan, CyclePhase phase, const JointVector &startDeg, const Eigen::Vector3d &goalMm,
                const ProfileSpec &profile, const PathLimits &limits, JointVector &endDeg);
    VoidResult joints(JointPlan &plan, CyclePhase phase, const JointVector &fromDeg, const JointVector &toDeg,
                  const CycleParameters &parameters);

    RobotModel m_model;
    std::array<JointLimits, kJointCount> m_scaledLimits{};
    CartesianLinePlanner m_lines;
    IkSolverSpoonSearch m_ik;
    JacobianSolverDh m_jacobian;
};

} // namespace spoonbot
