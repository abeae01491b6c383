#pragma once
// The meal log: watches the feeding session (it never starts a motion) and records each
// Feed as a bite of the current user's meal, and its rests — its steps' times, pauses, the stop that ended
// it and who pressed it, the IMU's largest tilt on the way to the mouth. A meal starts with
// the first Feed and ends with endMeal() or kMealIdleEndMs without a Feed. Each finished
// bite is appended at once to <directory>/<profile>.jsonl by a writer thread; a failed
// write turns logging off with loggingFailed(), Feed goes on.

#include "link/robotlink.h"
#include "session/feedingsession.h"
#include "session/mealrecord.h"
#include "session/meallogwriter.h"

#include <QObject>
#include <QTimer>

#include <functional>
#include <optional>

namespace spoonbot::session {

class MealTracker : public QObject
{
    Q_OBJECT

public:
    //! Reads the current profile's log at once; `nowMs` [ms since the epoch] empty = the
    //! wall clock (tests run on an emulated one).
    MealTracker(FeedingSession &session, link::RobotLink &link, QString directory,
                std::function<qint64()> nowMs = {}, QObject *parent = nullptr);

    //! Replaces the clock from now on (before the first profile is chosen).
    void setClock(std::function<qint64()> nowMs);
    qint64 nowMs() const { return m_clock(); }

    //! The open meal of the current profile; empty before its first Feed or after its end.
    const std::optional<MealRecord> &currentMeal() const { return m_meal; }
    //! The current profile's ended meals, oldest first (as read when the profile was chosen).
    const std::vector<MealRecord> &pastMeals() const { return m_past; }
    //! The bite in progress, if any.
    const std::optional<BiteRecord> &currentBite() const { return m_bite; }
    //! Ends the open meal now (End meal); nothing if none is open or a bite runs.
    void endMeal();
    //! Log file of `profile`.
    QString logPath(const QString &profile) const;
    //! Waits until every record is on disk (before a log is read back or exported).
    void flush() { m_writer.waitForIdle(); }
    bool loggingEnabled() const { return !m_writer.disabled(); }

signals:
    //! The open meal or the list of past meals changed.
    void mealChanged();
    //! Logging stopped: why, in words for the caregiver.
    void loggingFailed(const QString &message);

private:
    void onProfileChanged();
    //! Reads the meals of profile `name` (empty = none) from its log.
    void load(const QString &name);
    void onBiteStarted(int bowl);
    void onPhaseChanged(CaregiverPhase phase);
    void onStateChanged(SessionState state);
    void onStopped(StopSource source);
    void onTelemetry(const link::Telemetry &telemetry);
    //! Adds the time since the last change to the bite's current step.
    void accrue(qint64 nowMs);
    void endPause(qint64 nowMs);
    void closeBite(bool completed);
    void endMealAt(qint64 endMs);
    //! Ends the open meal when no Feed came for kMealIdleEndMs.
    void endIfIdle();

    FeedingSession &m_session;
    MealLogWriter m_writer;
    QString m_directory;
    std::function<qint64()> m_clock;
    QString m_profile;                  //!< whose meals these are; empty = none chosen
    std::optional<MealRecord> m_meal;
    std::vector<MealRecord> m_past;
    std::optional<BiteRecord> m_bite;
    CaregiverPhase m_phase = CaregiverPhase::None; //!< the bite's current step
    qint64 m_phaseSinceMs = 0;          //!< [ms since the epoch] it began (or last accrued)
    std::optional<qint64> m_pauseSinceMs; //!< [ms since the epoch] the running pause began
    qint64 m_lastBiteEndMs = 0;         //!< [ms since the epoch]
    QTimer m_idleTimer;
};

} // namespace spoonbot::session
