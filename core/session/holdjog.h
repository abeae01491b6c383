#pragma once
// Hold-to-jog for teaching: while a jog key or button is held, the spoon moves on in short
// steps, each a gentle teach move a little farther (FeedingSession::moveTo). A new step is
// sent only once the previous one runs with nothing queued behind it, so the arm is never
// more than one short step ahead of the hand. The hold ends on release, and — a deadman —
// when the input has not said "still held" for kHoldDeadmanMs (a lost release, a stuck
// key whose repeats stopped). Either way no step follows and the queued one is dropped:
// the arm stops at the end of the step in progress. Widget-free; tick() runs on its own
// timer, or on a test's emulated clock.

#include <QObject>
#include <QTimer>

#include <functional>

namespace spoonbot::session {

//! [ms] how often a held jog checks its deadman and may send a step.
inline constexpr int kHoldTickMs = 20;
//! [ms] a hold not refreshed for this long ends (lost release).
inline constexpr int kHoldDeadmanMs = 150;
//! [mm] one step of a held jog.
inline constexpr double kHoldStepMm = 2.0;

class HoldJog : public QObject
{
    Q_OBJECT

public:
    struct Hooks
    {
        std::function<bool()> step;       //!< sends one step; false = refused (the hold ends)
        std::function<bool()> readyForStep; //!< nothing queued: a new step may follow
        std::function<void()> dropQueued; //!< forgets the step queued behind the one running
    };
    //! `nowMs` [ms] empty = a steady wall clock and an own timer calling tick().
    explicit HoldJog(Hooks hooks, std::function<qint64()> nowMs = {}, QObject *parent = nullptr);

    //! Begins a hold: the first step at once.
    void press();
    //! The input is still held (a key's auto-repeat, a button still down).
    void refresh();
    void release();
    bool holding() const { return m_holding; }
    //! Ends a hold whose deadman expired, else sends the next step when the arm is ready.
    void tick();

signals:
    //! The hold ended: by release (false) or by the deadman (true).
    void holdEnded(bool lost);

private:
    void end(bool lost);

    Hooks m_hooks;
    std::function<qint64()> m_clock;
    bool m_ownTimer = false; //!< no clock given: the wall clock and m_timer drive tick()
    QTimer m_timer;
    bool m_holding = false;
    qint64 m_refreshedMs = 0; //!< [ms] the last sign that the input is held
};

} // namespace spoonbot::session
