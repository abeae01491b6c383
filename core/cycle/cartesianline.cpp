#include "cycle/cartesianline.h"

#include "cycle/jointplan.h"
#include "cycle/planlimits.h"
#include "cycle/viaplanner.h"
#include "common/numberformat.h"
#include "trajectory/planner.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>

namespace spoonbot {

namespace {

std::string point(const Eigen::Vector3d &p)
{
    return "(" + formatNumber(p.x(), 6) + ", " + formatNumber(p.y(), 6) + ", " + formatNumber(p.z(), 6) + ") mm";
}

Error lineError(const CartesianLineInput &in, const Error &e, const std::string &where)
{
    return Error{e.code, in.name + " " + where + ": " + e.message, e.joint};
}

//! s(t) from 0 to lengthMm: the path parameter rides as joint 1 of a single-segment plan so
//! that every profile of the trajectory module can time the path; the tip speed is ds/dt.
Result<Trajectory> planPathTiming(double lengthMm, const ProfileSpec &profile, const PathLimits &limits)
{
    TrajectoryInput in;
    in.goalDeg[0] = lengthMm;
    in.profile = profile;
    for (JointLimits &l : in.limits)
        l = JointLimits{-1.0, lengthMm + 1.0, limits.maxSpeedMmS, limits.maxAccelMmS2, limits.maxJerkMmS3};
    return planTrajectory(in);
}

} // namespace

CartesianLinePlanner::CartesianLinePlanner(const RobotModel &model)
    : m_ik(model)
    , m_limits(model.limits)
{
}

Result<std::vector<JointVector>> CartesianLinePlanner::solveNodes(const CartesianLineInput &in, const SpoonPose &start,
                                                                 double lengthMm, int intervals, bool &stepTooLarge)
{
    stepTooLarge = false;
    std::vector<JointVector> nodes;
    nodes.reserve(static_cast<std::size_t>(intervals + 1));
    nodes.push_back(in.startDeg);
    const Eigen::Vector3d direction = (in.goalMm - start.tipMm) / lengthMm;
    for (int k = 1; k <= intervals; ++k) {
        const double sMm = lengthMm * k / intervals;
        const SpoonTarget target{start.tipMm + sMm * direction, start.pitchDeg};
        // Built only for an error: formatting costs more than a node's IK.
        const auto where = [&] { return "at s = " + formatNumber(sMm, 6) + " mm " + point(target.tipMm); };
        // Seeded by extrapolating the last two nodes: that lands O(h^2) from the solution
        // instead of O(h), so Newton needs about one step less; the joint step below is still
        // measured from the last node.
        const JointVector seed = k >= 2 ? JointVector(2.0 * nodes[nodes.size() - 1] - nodes[nodes.size() - 2]) : nodes.back();
        Result<JointVector> q = m_ik.cartToJnt(target, seed);
        if (!q)
            return lineError(in, q.error(), where());
        const double step = (*q - nodes.back()).cwiseAbs().maxCoeff();
        stepTooLarge = step > kMaxNodeStepDeg;
        if (stepTooLarge) {
            return Error{ErrorCode::Infeasible, in.name + " " + where() + ": inverse kinematics jumps "
                                                    + formatNumber(step, 6) + " deg to another branch; limit is "
                                                    + formatNumber(kMaxNodeStepDeg, 6) + " deg per node"};
        }
        SpoonTaskJacobian J = m_ik.lastTaskJacobian();
        J.row(3) *= kPitchLengthMm;
        // Every singular value >= the minimum exactly when J J^T - min^2 I is positive
        // definite: a 4x4 Cholesky per node, the eigenvalues only for the message.
        const Eigen::Matrix4d JJt = J * J.transpose();
        const double minimum2 = kMinSingularValueMm * kMinSingularValueMm;
        if ((JJt - minimum2 * Eigen::Matrix4d::Identity()).llt().info() != Eigen::Success) {
            const double smallest = std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(
                                                                JJt, Eigen::EigenvaluesOnly).eigenvalues()[0]));
            return Error{ErrorCode::Singular, in.name + " " + where() + ": the arm is near a singular configuration "
                                                  "(smallest task singular value " + formatNumber(smallest, 6)
                                                  + " mm/rad; at least " + formatNumber(kMinSingularValueMm, 6)
                                                  + " mm/rad needed)"};
        }
        nodes.push_back(*q);
    }
    return nodes;
}

std::pair<double, double> CartesianLinePlanner::deviation(const CartesianPiece &piece, const SpoonPose &start,
                                                          const Eigen::Vector3d &direction) const
{
    const int intervals = static_cast<int>(piece.nodesDeg().size()) - 1;
    double worstMm = 0.0;
    double worstDeg = 0.0;
    for (int k = 0; k < intervals; ++k) {
        const double sMm = piece.lengthMm() * (k + 0.5) / intervals;
        const JointVector q = piece.configurationAt(sMm);
        const SpoonPose pose = m_ik.fk().jntToSpoon(q);
        worstMm = std::max(worstMm, (pose.tipMm - (start.tipMm + sMm * direction)).norm());
        worstDeg = std::max(worstDeg, std::abs(pitchDifferenceDeg(pose.pitchDeg, start.pitchDeg)));
    }
    return {worstMm, worstDeg};
}

Result<CartesianPiece> CartesianLinePlanner::planLine(const CartesianLineInput &in)
{
    if (!in.startDeg.allFinite() || !in.goalMm.allFinite())
        return Error{ErrorCode::InvalidArgument, in.name + ": start or goal is not a number"};
    if (!stopsAtRest(in.profile)) {
        return Error{ErrorCode::Infeasible, in.name + ": profile " + toString(in.profile)
                                                + " does not start and end at rest; a Cartesian line needs one that does"};
    }
    const SpoonPose start = m_ik.fk().jntToSpoon(in.startDeg);
    const double lengthMm = (in.goalMm - start.tipMm).norm();
    if (lengthMm < 1e-6)
        return Error{ErrorCode::InvalidArgument, in.name + ": line from " + point(start.tipMm) + " has no length"};
    Result<Trajectory> timing = planPathTiming(lengthMm, in.profile, in.limits);
    if (!timing)
        return lineError(in, timing.error(), "tip limits");
    const Eigen::Vector3d direction = (in.goalMm - start.tipMm) / lengthMm;

    int intervals = std::max(kMinIntervals, static_cast<int>(std::ceil(lengthMm / kNodeSpacingMm)));
    for (;; intervals *= 2) {
        bool stepTooLarge = false;
        Result<std::vector<JointVector>> nodes = solveNodes(in, start, lengthMm, intervals, stepTooLarge);
        // A large joint step between nodes may only mean the nodes are too far apart (the arm
        // turns fast near the edge of its reach); it is a branch jump if it stays when they are not.
        if (!nodes && stepTooLarge && intervals * 2 <= kMaxIntervals)
            continue;
        if (!nodes)
            return nodes.error();
        CartesianPiece piece(std::move(nodes).value(), lengthMm, *timing);
        const auto [offMm, offDeg] = deviation(piece, start, direction);
        if (offMm <= kLineToleranceMm && offDeg <= kPitchToleranceDeg) {
            JointPlan check;
            check.append(in.name, piece);
            const std::vector<LimitViolation> violations = findLimitViolations(check, m_limits);
            if (!violations.empty())
                return limitError(check, violations.front(), "slow the tip along " + in.name);
            return piece;
        }
        if (intervals * 2 > kMaxIntervals) {
            return Error{ErrorCode::Infeasible, in.name + " from " + point(start.tipMm) + ": the joint path strays "
                                                    + formatNumber(offMm, 6) + " mm / " + formatNumber(offDeg, 6)
                                                    + " deg from the line even with " + std::to_string(intervals)
                                                    + " intervals"};
        }
    }
}

} // namespace spoonbot
