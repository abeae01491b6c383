#pragma once
// One feeding session on the robot link: plans a whole cycle from the current user's taught
// poses and runs it, reports the caregiver's phase and progress, waits at the mouth for
// Done, N s, or N s unless Done (with extra time; feedingsessionwait.cpp), moves the arm gently for teaching, and latches STOP until the
// caregiver clears it. After a stop on the way, the spoon is brought back (takeSpoonBack,
// goHome: planned by the cycle planner, run like Feed) before Feed is offered again.
// Widget-free; the screens only call it and listen.

#include "common/error.h"
#include "cycle/feedingcycle.h"
#include "link/robotlink.h"
#include "robot/robotmodel.h"
#include "session/caregiverphase.h"
#include "session/motion.h"
#include "session/stopsource.h"
#include "session/userprofile.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

namespace spoonbot::session {

enum class SessionState {
    NotConnected,
    Connecting,
    Ready,          //!< connected, idle, nothing latched
    Moving,         //!< a cycle or a teach move runs
    Paused,
    WaitingForDone, //!< at the mouth; done() retracts
    Stopped,        //!< STOP latched; clearStop() first
    Fault,          //!< the firmware or the link failed; faultReason() says why
};

//! Fraction of every joint's rate limits used by teach moves (gentle).
inline constexpr double kTeachSpeedFraction = 0.25;
//! Closer than this to a pose the arm counts as there [deg] (below the link's start check).
inline constexpr double kAtPoseToleranceDeg = 0.05;

class FeedingSession : public QObject
{
    Q_OBJECT

public:
    FeedingSession(link::RobotLink &link, const RobotModel &model, QObject *parent = nullptr);

    void setModel(const RobotModel &model);
    const RobotModel &model() const { return m_model; }
    //! The current user; empty = none chosen.
    void setProfile(const std::optional<UserProfile> &profile);
    const std::optional<UserProfile> &profile() const { return m_profile; }

    //! Empty when Feed can run for `bowl` (0-based); otherwise why not, in plain words.
    QString feedBlockedReason(int bowl) const;
    //! Plans the cycle to `bowl` (0-based) from where the arm is and starts it.
    VoidResult feed(int bowl);
    //! Runs a planned cycle (the command line plans its own from a poses file): gently to its
    //! start first if the arm is elsewhere, then as feed() does — phases, progress, Done.
    VoidResult runCycle(const FeedingPlan &cycle);
    //! Runs one plan (the Engineering screen's curve, the command line's move) through the
    //! link's gate; its handle says how it goes and ends, and once it is reached the
    //! session knows the arm holds its end.
    Result<std::shared_ptr<const Motion>> runPlan(const ExecutablePlan &plan);
    //! The handle of the newest motion started (any source); empty before the first.
    std::shared_ptr<const Motion> motion() const { return m_motion; }
    //! At the mouth: retreat and return home. Ignored during a timed wait that Done may
    //! not end (the profile's doneEndsWait).
    void done();
    //! At the mouth, Done ends the wait now (always, except in a timed wait without Done).
    bool doneAllowed() const;
    //! A timed wait at the mouth runs: how long it still lasts [s]; empty otherwise.
    std::optional<double> mouthWaitLeftS() const;
    //! Adds `seconds` to the timed wait running at the mouth ("extra time"); false if none runs.
    bool extendMouthWait(double seconds);
    void pause();
    void resume();
    //! Stops at once and latches, whatever the link's state, until clearStop(); `source`
    //! says who stopped (stoppedBy() reports it).
    void stop(spoonbot::session::StopSource source = StopSource::Program);
    //! Clears a latched stop or fault; refused (clearRefused) while the STOP button on the
    //! robot is pressed, which the firmware would refuse too.
    void clearStop();
    //! The STOP button on the robot is pressed or its wire cut (STATUS of the firmware).
    bool stopButtonPressed() const { return m_stopButton; }
    //! True after a STOP left a cycle on its way (bowl, transit, mouth) until the spoon is
    //! home again; meanwhile Feed is refused and these two are offered.
    bool needsWayBack() const { return m_stoppedAt.has_value(); }
    //! Slowly out the way the spoon came (up out of the bowl, or back along the approach
    //! line from the mouth), then home; the cycle's steps and progress show it.
    VoidResult takeSpoonBack();
    //! Slowly straight home from where it stopped.
    VoidResult goHome();
    //! Rest during the meal: parks the arm gently at the profile's rest pose (else home),
    //! away from the face. resting() holds until the next Feed, which resumes the meal.
    VoidResult rest();
    bool resting() const { return m_resting; }
    //! Moves gently (kTeachSpeedFraction of the limits) to `targetDeg`. While a teach move
    //! runs, the newest target is queued and follows it.
    VoidResult moveTo(const JointVector &targetDeg);
    //! A teach target waits behind the running teach move.
    bool moveQueued() const { return m_queuedTargetDeg.has_value(); }
    //! Forgets the queued teach target: the arm stops where the running move ends.
    void dropQueuedMove() { m_queuedTargetDeg.reset(); }

    SessionState state() const { return m_state; }
    bool stopLatched() const { return m_stopLatched; }
    CaregiverPhase phase() const { return m_phase; }
    //! [0, 1] of the whole cycle, retreat included.
    double progress() const { return m_progress; }
    //! The last link error in words (fault, disconnect, rejected plan).
    const QString &faultReason() const { return m_faultReason; }
    //! Where the arm is held [deg]: its commanded pose, or the model's home while unpowered.
    JointVector holdingDeg() const;
    //! Where to draw the arm now [deg]: the firmware's commanded pose while the servos are
    //! powered (it moves), else holdingDeg() (the firmware reports zeros for unpowered servos).
    JointVector livePoseDeg() const;
    //! The joint plan of the running or last cycle (to_home prelude included); may be empty.
    const JointPlan &cyclePlan() const { return m_cyclePlan; }

signals:
    void stateChanged(spoonbot::session::SessionState state);
    //! setProfile() was called (a new user, or the same one edited).
    void profileChanged();
    void phaseChanged(spoonbot::session::CaregiverPhase phase);
    void progressChanged(double fraction);
    //! feed() started a cycle: cyclePlan() is the motion up to the mouth (and back with a dwell).
    void cycleStarted();
    //! feed() started the bite to `bowl` (0-based); cycleStarted() came just before.
    void biteStarted(int bowl);
    //! STOP latched, by `source` (the firmware's own stops too); once per latch.
    void stoppedBy(spoonbot::session::StopSource source);
    //! The arm is back home after a whole cycle.
    void cycleFinished();
    //! A teach move reached its target (none queued after it).
    void moveFinished();
    //! The STOP button on the robot was pressed or released.
    void stopButtonChanged(bool pressed);
    //! clearStop() did nothing, for `reason`.
    void clearRefused(const QString &reason);
    //! Every STATUS during a timed wait at the mouth: the time still left [s].
    void mouthWaitTicked(double leftS);
    //! rest() began a rest (true), or Feed ended it (false).
    void restingChanged(bool resting);

private:
    //! Latches STOP and forgets every motion in progress or queued (no signal).
    void latchStop();
    enum class Activity { None, Feeding, Returning, Teaching, Plan, Resting };

    Result<Trajectory> gentleMove(const JointVector &fromDeg, const JointVector &toDeg) const;
    //! Runs a cycle-like plan (feed or a way back): progress, phases, cycleStarted().
    VoidResult start(JointPlan plan, const std::optional<JointPlan> &afterContinue, Activity activity);
    VoidResult wayBack(StopPlace place);
    //! The one place a motion starts (feedingsessionmoves.cpp).
    VoidResult run(const ExecutablePlan &plan, Activity activity);
    void onProgress(double executedS, double durationS, const QString &phase);
    void onFinished();
    //! The timed wait at the mouth ends at the firmware's clock (feedingsessionwait.cpp).
    void onWaitTelemetry(const link::Telemetry &telemetry);
    //! Runs the retreat after the mouth.
    void retreat();
    void onStopped();
    void endCycle();
    void setPhase(CaregiverPhase phase);
    void updateState();

    link::RobotLink &m_link;
    RobotModel m_model;
    std::unique_ptr<FeedingCyclePlanner> m_planner;
    std::optional<UserProfile> m_profile;
    SessionState m_state = SessionState::NotConnected;
    Activity m_activity = Activity::None;
    bool m_stopLatched = false;
    bool m_stopButton = false;
    bool m_waitingForDone = false;
    bool m_resting = false;
    double m_mouthWaitS = 0.0;             //!< [s] timed wait of the running feed; 0 = for Done
    std::optional<std::uint32_t> m_waitEndMs; //!< [ms, firmware uptime] the timed wait ends
    CaregiverPhase m_phase = CaregiverPhase::None;
    double m_progress = 0.0;
    QString m_faultReason;
    JointPlan m_cyclePlan;
    std::optional<JointPlan> m_afterContinue;
    int m_cycleBowl = 0;          //!< 0-based bowl of the last cycle
    std::string m_plannerPhase;   //!< planner phase of the last setpoint played ("dip", ...)
    std::optional<StopPlace> m_stoppedAt; //!< where a stop left the cycle; empty = home
    double m_cycleOffsetS = 0.0;  //!< [s] of the cycle before the running plan
    double m_cycleTotalS = 0.0;   //!< [s] whole cycle
    std::optional<JointVector> m_planEndDeg;    //!< [deg] where the running plan ends
    std::optional<JointVector> m_heldDeg;       //!< [deg] where the last finished plan left the arm
    std::optional<JointVector> m_queuedTargetDeg; //!< [deg] next teach target
    std::shared_ptr<Motion> m_motion;             //!< the newest motion's handle
};

//! "Ready", "Moving", "Stopped", ... (translated).
QString displayName(SessionState state);

} // namespace spoonbot::session
