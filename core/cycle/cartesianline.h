#pragma once
// A straight line of the spoon tip in task space with the spoon pitch held at its start
// value, time-scaled by any rest-to-rest profile, solved by seeded IK at nodes along the
// line and joined smoothly (cartesianpiece.h). Used for the dip, scoop and lift at the bowl
// and the slow approach to and retreat from the mouth.
//
// Refused with the reason if the line is unreachable or leaves a joint limit at a node
// (OutOfReach / JointLimit from IK), comes near a singularity (Singular), makes IK jump to
// another branch (Infeasible), or would need a joint beyond its rate limits (JointLimit).
// The result is verified by FK between the nodes: on the line within kLineToleranceMm,
// pitch within kPitchToleranceDeg (nodes are doubled until it is, and while a joint step
// between nodes exceeds kMaxNodeStepDeg).

#include "common/error.h"
#include "cycle/cartesianpiece.h"
#include "cycle/iksolverspoonlocal.h"
#include "robot/robotmodel.h"
#include "trajectory/profilespec.h"

#include <Eigen/Core>

#include <string>

namespace spoonbot {

//! Limits of the tip along a path.
struct PathLimits
{
    double maxSpeedMmS = 30.0;    //!< [mm/s] > 0
    double maxAccelMmS2 = 100.0;  //!< [mm/s^2] > 0
    double maxJerkMmS3 = 1000.0;  //!< [mm/s^3] > 0
};

struct CartesianLineInput
{
    JointVector startDeg = JointVector::Zero();          //!< [deg] where the line starts (its tip and pitch)
    Eigen::Vector3d goalMm = Eigen::Vector3d::Zero();   //!< [mm] tip at the end, base frame
    ProfileSpec profile;                                 //!< time scaling of the path (starts and ends at rest)
    PathLimits limits;
    std::string name = "line";                           //!< names the line in errors
};

class CartesianLinePlanner
{
public:
    static constexpr double kNodeSpacingMm = 10.0;     //!< [mm] first try of the node spacing
    static constexpr int kMinIntervals = 3;
    static constexpr int kMaxIntervals = 256;
    static constexpr double kLineToleranceMm = 0.01;   //!< [mm] verified distance from the line
    static constexpr double kPitchToleranceDeg = 0.01; //!< [deg] verified pitch deviation
    static constexpr double kMaxNodeStepDeg = 15.0;    //!< [deg] larger joint step between nodes = branch jump
    static constexpr double kPitchLengthMm = 100.0;    //!< [mm] weighs pitch against position in the singularity test
    static constexpr double kMinSingularValueMm = 10.0; //!< [mm/rad] smaller = near a singularity

    explicit CartesianLinePlanner(const RobotModel &model);

    Result<CartesianPiece> planLine(const CartesianLineInput &input);

    //! Joint limits the lines must keep (the model's by default).
    void setJointLimits(const std::array<JointLimits, kJointCount> &limits) { m_limits = limits; }
    IkSolverSpoonLocal &ik() { return m_ik; }

private:
    //! `stepTooLarge`: it failed on a joint step above kMaxNodeStepDeg (more nodes may help).
    Result<std::vector<JointVector>> solveNodes(const CartesianLineInput &input, const SpoonPose &start,
                                                double lengthMm, int intervals, bool &stepTooLarge);
    //! Largest distance from the line [mm] and pitch error [deg] between the nodes.
    std::pair<double, double> deviation(const CartesianPiece &piece, const SpoonPose &start,
                                        const Eigen::Vector3d &directionMm) const;

    IkSolverSpoonLocal m_ik;
    std::array<JointLimits, kJointCount> m_limits{};
};

} // namespace spoonbot
