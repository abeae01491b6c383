#include "session/feedingsession.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace spoonbot::session {

namespace {

bool atPose(const JointVector &aDeg, const JointVector &bDeg)
{
    return (aDeg - bDeg).cwiseAbs().maxCoeff() <= kAtPoseToleranceDeg;
}

} // namespace

FeedingSession::FeedingSession(link::RobotLink &link, const RobotModel &model, QObject *parent)
    : QObject(parent)
    , m_link(link)
    , m_model(model)
    , m_planner(std::make_unique<FeedingCyclePlanner>(model))
{
    connect(&m_link, &link::RobotLink::stateChanged, this, &FeedingSession::updateState);
    connect(&m_link, &link::RobotLink::progress, this, &FeedingSession::onProgress);
    connect(&m_link, &link::RobotLink::finished, this, &FeedingSession::onFinished);
    connect(&m_link, &link::RobotLink::stopped, this, &FeedingSession::onStopped);
    connect(&m_link, &link::RobotLink::telemetry, this, &FeedingSession::onWaitTelemetry);
    connect(&m_link, &link::RobotLink::errorOccurred, this,
            [this](const link::LinkError &error) {
                m_faultReason = error.message;
                if (m_motion && m_link.state() == link::LinkState::Faulted)
                    m_motion->end(Motion::Outcome::Failed, error.message);
            });
    connect(&m_link, &link::RobotLink::telemetry, this, [this](const link::Telemetry &telemetry) {
        if (telemetry.stopButton == m_stopButton)
            return;
        m_stopButton = telemetry.stopButton;
        emit stopButtonChanged(m_stopButton);
    });
    connect(&m_link, &link::RobotLink::disconnected, this, [this](const QString &reason) {
        m_faultReason = reason;
        if (m_stopButton) { // unknown while disconnected; the next STATUS says again
            m_stopButton = false;
            emit stopButtonChanged(false);
        }
        if (m_motion)
            m_motion->end(Motion::Outcome::Failed, reason);
        m_activity = Activity::None;
        m_waitingForDone = false;
        m_waitEndMs.reset();
        m_afterContinue.reset();
        m_heldDeg.reset();
        m_queuedTargetDeg.reset();
        m_stoppedAt.reset(); // where it is now is unknown; Feed's gentle way home starts over
        updateState();
    });
    updateState();
}

void FeedingSession::setModel(const RobotModel &model)
{
    m_model = model;
    m_planner = std::make_unique<FeedingCyclePlanner>(model);
}

void FeedingSession::setProfile(const std::optional<UserProfile> &profile)
{
    m_profile = profile;
    emit profileChanged();
    emit stateChanged(m_state); // Feed's availability depends on the profile
}

QString FeedingSession::feedBlockedReason(int bowl) const
{
    switch (m_state) {
    case SessionState::Stopped: return tr("Stopped. Press Clear stop when it is safe.");
    case SessionState::Fault: return tr("Robot fault: %1. Press Clear stop to try again.").arg(m_faultReason);
    case SessionState::NotConnected: return tr("The robot is not connected. Choose it on the Settings screen.");
    case SessionState::Connecting: return tr("Connecting to the robot…");
    case SessionState::Moving:
    case SessionState::Paused: return tr("The arm is busy with a movement.");
    case SessionState::WaitingForDone: return tr("Press Done first: the spoon is at the mouth.");
    case SessionState::Ready: break;
    }
    if (m_stoppedAt)
        return tr("The spoon did not get back home after the stop. Take the spoon back or send it home first.");
    if (!m_profile)
        return tr("Choose or create a user profile on the Teach screen.");
    QStringList missing;
    if (!m_profile->homeDeg)
        missing << tr("home");
    if (!m_profile->bowlTaught(bowl))
        missing << tr("bowl %1").arg(bowl + 1);
    if (!m_profile->mouthDeg)
        missing << tr("mouth");
    if (!missing.isEmpty())
        return tr("Not taught yet: %1. Teach it on the Teach screen.").arg(missing.join(tr(", ")));
    return {};
}

JointVector FeedingSession::livePoseDeg() const
{
    const link::Telemetry &t = m_link.lastTelemetry();
    return t.servosPowered ? t.commandedDeg : holdingDeg();
}

JointVector FeedingSession::holdingDeg() const
{
    if (m_heldDeg)
        return *m_heldDeg;
    const link::Telemetry &t = m_link.lastTelemetry();
    // An unpowered arm rests where its servos were left; the model's home is the best guess,
    // and the firmware takes the first setpoint as it is.
    return t.servosPowered ? t.commandedDeg : m_model.homeDeg;
}

VoidResult FeedingSession::feed(int bowl)
{
    if (const QString reason = feedBlockedReason(bowl); !reason.isEmpty())
        return Error{ErrorCode::Infeasible, reason.toStdString()};
    Result<CycleRequest> request = toCycleRequest(*m_profile, bowl);
    if (!request)
        return request.error();
    // A timed wait is the session's, not the plan's: Done can end it, extra time lengthen it.
    CycleParameters parameters = request->parameters;
    const double waitS = parameters.dwellS;
    parameters.dwellS = 0.0;
    Result<FeedingPlan> cycle = m_planner->plan(request->poses, parameters);
    if (!cycle)
        return cycle.error();
    m_cycleBowl = bowl;
    if (VoidResult s = runCycle(*cycle); !s)
        return s;
    m_mouthWaitS = waitS;
    if (std::exchange(m_resting, false))
        emit restingChanged(false);
    emit biteStarted(bowl);
    return Done{};
}

VoidResult FeedingSession::runCycle(const FeedingPlan &cycle)
{
    if (m_state != SessionState::Ready)
        return Error{ErrorCode::Infeasible, feedBlockedReason(m_cycleBowl).toStdString()};
    m_mouthWaitS = 0.0; // a planned cycle holds its own dwell
    JointPlan whole;
    const JointVector startDeg = holdingDeg();
    const JointVector homeDeg = cycle.plan.at(0.0).q;
    if (!atPose(startDeg, homeDeg)) {
        Result<Trajectory> toHome = gentleMove(startDeg, homeDeg);
        if (!toHome)
            return toHome.error();
        whole.append(phaseName(CyclePhase::ToHome), std::move(toHome).value());
    }
    whole.append(cycle.plan);
    return start(std::move(whole), cycle.afterContinue, Activity::Feeding);
}

VoidResult FeedingSession::start(JointPlan plan, const std::optional<JointPlan> &afterContinue, Activity activity)
{
    m_afterContinue = afterContinue;
    m_cycleOffsetS = 0.0;
    m_cycleTotalS = plan.durationS() + (m_afterContinue ? m_afterContinue->durationS() : 0.0);
    if (VoidResult s = run(sharedExecutablePlan(plan), activity); !s) {
        m_afterContinue.reset();
        return s;
    }
    m_cyclePlan = std::move(plan);
    m_plannerPhase = m_cyclePlan.segments().front().phase; // until the firmware reports one
    emit cycleStarted();
    m_progress = 0.0;
    emit progressChanged(m_progress);
    setPhase(caregiverPhaseOf(m_cyclePlan.segments().front().phase));
    return Done{};
}

VoidResult FeedingSession::takeSpoonBack() { return wayBack(m_stoppedAt.value_or(StopPlace::Free)); }

VoidResult FeedingSession::goHome() { return wayBack(StopPlace::Free); }

VoidResult FeedingSession::wayBack(StopPlace place)
{
    if (m_state != SessionState::Ready)
        return Error{ErrorCode::Infeasible, feedBlockedReason(m_cycleBowl).toStdString()};
    if (!m_stoppedAt || !m_profile)
        return Error{ErrorCode::Infeasible, tr("There is nothing to bring back: the spoon is home.").toStdString()};
    Result<CycleRequest> request = toCycleRequest(*m_profile, m_cycleBowl);
    if (!request)
        return request.error();
    CycleParameters parameters = request->parameters;
    parameters.preset = SpeedPreset::Gentle; // after a stop, slow and calm
    Result<JointPlan> back = m_planner->planBack(request->poses, parameters, holdingDeg(), place);
    if (!back)
        return back.error();
    return start(std::move(back).value(), std::nullopt, Activity::Returning);
}

void FeedingSession::retreat()
{
    if (m_state != SessionState::WaitingForDone || !m_afterContinue)
        return;
    m_waitEndMs.reset();
    const JointPlan retreat = *m_afterContinue;
    m_cycleOffsetS = m_cycleTotalS - retreat.durationS();
    m_waitingForDone = false;
    if (VoidResult s = run(sharedExecutablePlan(retreat), Activity::Returning); !s) {
        m_waitingForDone = true;
        m_faultReason = QString::fromStdString(s.error().message);
        updateState();
        return;
    }
    m_afterContinue.reset();
    setPhase(CaregiverPhase::Returning);
}

void FeedingSession::pause() { m_link.pause(); }

void FeedingSession::resume() { m_link.resume(); }

void FeedingSession::latchStop()
{
    // A cycle (or a way back) stopped on its way: the spoon must be brought back first.
    if (m_waitingForDone || m_activity == Activity::Feeding || m_activity == Activity::Returning)
        m_stoppedAt = stopPlaceOf(m_plannerPhase);
    if (m_motion)
        m_motion->end(Motion::Outcome::Stopped, tr("stopped: STOP latched"));
    m_stopLatched = true;
    m_activity = Activity::None;
    m_waitingForDone = false;
    m_waitEndMs.reset();
    m_afterContinue.reset();
    m_queuedTargetDeg.reset();
    m_heldDeg.reset();
}

void FeedingSession::stop(StopSource source)
{
    const bool wasLatched = m_stopLatched;
    latchStop();
    m_link.stop();
    if (!wasLatched)
        emit stoppedBy(source);
    updateState();
}

void FeedingSession::clearStop()
{
    if (m_stopButton) {
        emit clearRefused(tr("The STOP button on the robot is pressed: release it, then press Clear stop."));
        return;
    }
    if (m_stoppedAt && m_profile && m_profile->homeDeg && atPose(holdingDeg(), *m_profile->homeDeg))
        m_stoppedAt.reset(); // stopped before it left home
    m_stopLatched = false;
    m_link.clearFault();
    setPhase(CaregiverPhase::None);
    updateState();
}

void FeedingSession::onProgress(double executedS, double /*durationS*/, const QString &phase)
{
    if (m_motion)
        m_motion->setPlayedS(executedS);
    if (m_activity != Activity::Feeding && m_activity != Activity::Returning)
        return;
    if (m_cycleTotalS > 0.0) {
        m_progress = std::clamp((m_cycleOffsetS + executedS) / m_cycleTotalS, 0.0, 1.0);
        emit progressChanged(m_progress);
    }
    m_plannerPhase = phase.toStdString();
    if (const CaregiverPhase p = caregiverPhaseOf(m_plannerPhase); p != CaregiverPhase::None)
        setPhase(p);
}

void FeedingSession::onFinished()
{
    const Activity finished = m_activity;
    m_heldDeg = finished == Activity::None ? std::nullopt : m_planEndDeg;
    if (m_motion)
        m_motion->end(Motion::Outcome::Reached);
    m_activity = Activity::None;
    if (finished == Activity::Feeding && m_afterContinue) {
        m_waitingForDone = true;
        if (m_mouthWaitS > 0.0)
            m_waitEndMs = m_link.lastTelemetry().uptimeMs + static_cast<std::uint32_t>(std::lround(m_mouthWaitS * 1000.0));
        setPhase(CaregiverPhase::Waiting);
        updateState();
    } else if (finished == Activity::Feeding || finished == Activity::Returning) {
        endCycle();
    } else if (finished == Activity::Plan || finished == Activity::Resting) {
        updateState();
    } else if (finished == Activity::Teaching) {
        updateState();
        if (m_queuedTargetDeg) {
            const JointVector next = *m_queuedTargetDeg;
            m_queuedTargetDeg.reset();
            if (VoidResult s = moveTo(next); !s)
                m_faultReason = QString::fromStdString(s.error().message);
        } else {
            emit moveFinished();
        }
    }
}

void FeedingSession::endCycle()
{
    m_stoppedAt.reset();
    m_progress = 1.0;
    emit progressChanged(m_progress);
    setPhase(CaregiverPhase::Done);
    updateState();
    emit cycleFinished();
}

void FeedingSession::onStopped()
{
    // A STOP from anywhere (this session, the firmware) latches here too.
    const bool wasLatched = m_stopLatched;
    latchStop();
    if (!wasLatched)
        emit stoppedBy(StopSource::Firmware);
    updateState();
}

void FeedingSession::setPhase(CaregiverPhase phase)
{
    if (phase == m_phase)
        return;
    m_phase = phase;
    emit phaseChanged(phase);
}

void FeedingSession::updateState()
{
    SessionState next = SessionState::Ready;
    switch (m_link.state()) {
    case link::LinkState::Disconnected: next = SessionState::NotConnected; break;
    case link::LinkState::Connecting: next = SessionState::Connecting; break;
    case link::LinkState::Starting:
    case link::LinkState::Running: next = SessionState::Moving; break;
    case link::LinkState::Paused: next = SessionState::Paused; break;
    case link::LinkState::Stopped: next = SessionState::Stopped; break;
    case link::LinkState::Faulted: next = SessionState::Fault; break;
    case link::LinkState::Ready:
        next = m_waitingForDone ? SessionState::WaitingForDone
                                : (m_activity == Activity::None ? SessionState::Ready : SessionState::Moving);
        break;
    }
    if (m_stopLatched)
        next = SessionState::Stopped;
    if (next == m_state)
        return;
    m_state = next;
    emit stateChanged(m_state);
}

QString displayName(SessionState state)
{
    switch (state) {
    case SessionState::NotConnected: return FeedingSession::tr("Not connected");
    case SessionState::Connecting: return FeedingSession::tr("Connecting");
    case SessionState::Ready: return FeedingSession::tr("Ready");
    case SessionState::Moving: return FeedingSession::tr("Moving");
    case SessionState::Paused: return FeedingSession::tr("Paused");
    case SessionState::WaitingForDone: return FeedingSession::tr("Waiting for Done");
    case SessionState::Stopped: return FeedingSession::tr("Stopped");
    case SessionState::Fault: return FeedingSession::tr("Fault");
    }
    return {};
}

} // namespace spoonbot::session
