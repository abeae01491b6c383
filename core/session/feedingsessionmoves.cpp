// FeedingSession: the motions that are not a feeding cycle — gentle teach moves and plans
// run from the Engineering screen or the command line. Every motion starts in run(), so the
// session always knows where the arm will be, and every one passes the link's gate.

#include "session/feedingsession.h"

#include "trajectory/planner.h"

#include <string>
#include <utility>

namespace spoonbot::session {

Result<Trajectory> FeedingSession::gentleMove(const JointVector &fromDeg, const JointVector &toDeg) const
{
    TrajectoryInput in;
    in.startDeg = fromDeg;
    in.goalDeg = toDeg;
    in.profile = ProfileSpec{ProfileKind::Polynomial, 5};
    in.limits = m_model.limits;
    for (JointLimits &l : in.limits) {
        l.maxVelocityDegS *= kTeachSpeedFraction;
        l.maxAccelDegS2 *= kTeachSpeedFraction;
        l.maxJerkDegS3 *= kTeachSpeedFraction;
    }
    return planTrajectory(in);
}

VoidResult FeedingSession::moveTo(const JointVector &targetDeg)
{
    for (int j = 0; j < kJointCount; ++j) {
        const JointLimits &l = m_model.limits[static_cast<std::size_t>(j)];
        if (!(targetDeg[j] >= l.minDeg && targetDeg[j] <= l.maxDeg)) {
            return Error{ErrorCode::JointLimit,
                         "joint " + std::to_string(j + 1) + " target is " + std::to_string(targetDeg[j])
                             + " deg; its range is " + std::to_string(l.minDeg) + " to " + std::to_string(l.maxDeg)
                             + " deg",
                         j};
        }
    }
    if (m_activity == Activity::Teaching) {
        m_queuedTargetDeg = targetDeg;
        return Done{};
    }
    if (m_state != SessionState::Ready)
        return Error{ErrorCode::Infeasible, feedBlockedReason(0).toStdString()};
    Result<Trajectory> move = gentleMove(holdingDeg(), targetDeg);
    if (!move)
        return move.error();
    return run(toExecutablePlan(*move), Activity::Teaching);
}

VoidResult FeedingSession::rest()
{
    if (m_state != SessionState::Ready || m_stoppedAt) // busy, or the spoon is not home yet
        return Error{ErrorCode::Infeasible, feedBlockedReason(m_cycleBowl).toStdString()};
    if (!m_profile || !(m_profile->restDeg || m_profile->homeDeg))
        return Error{ErrorCode::Infeasible, tr("Teach home (or a rest pose) first.").toStdString()};
    const JointVector restDeg = m_profile->restDeg.value_or(*m_profile->homeDeg);
    if ((holdingDeg() - restDeg).cwiseAbs().maxCoeff() > kAtPoseToleranceDeg) {
        Result<Trajectory> move = gentleMove(holdingDeg(), restDeg);
        if (!move)
            return move.error();
        if (VoidResult s = run(toExecutablePlan(*move), Activity::Resting); !s)
            return s;
    }
    if (!std::exchange(m_resting, true))
        emit restingChanged(true);
    return Done{};
}

Result<std::shared_ptr<const Motion>> FeedingSession::runPlan(const ExecutablePlan &plan)
{
    if (m_state != SessionState::Ready)
        return Error{ErrorCode::Infeasible, feedBlockedReason(0).toStdString()};
    if (VoidResult s = run(plan, Activity::Plan); !s)
        return s.error();
    return std::shared_ptr<const Motion>(m_motion);
}

VoidResult FeedingSession::run(const ExecutablePlan &plan, Activity activity)
{
    if (VoidResult s = m_link.execute(plan); !s)
        return s;
    m_activity = activity;
    m_planEndDeg = plan.at(plan.durationS).q;
    if (m_motion)
        m_motion->end(Motion::Outcome::Failed, QStringLiteral("another motion started"));
    m_motion = std::make_shared<Motion>(plan.durationS, *m_planEndDeg);
    m_heldDeg.reset();
    updateState();
    return Done{};
}

} // namespace spoonbot::session
