// Hold-to-jog: the deadman and the pacing exactly on a fake clock; then on the simulated
// robot (emulated clock), a held jog moves the spoon up, and after a release or a lost
// release (no more refreshes) the commanded pose stops changing within 300 ms.

#include "common/testmain.h"
#include "core/link/simbench.h"
#include "kinematics/fksolverdh.h"
#include "sessionposes.h"
#include "session/feedingsession.h"
#include "session/holdjog.h"
#include "session/teachmath.h"

#include <QSignalSpy>

using namespace spoonbot;
using namespace spoonbot::session;

namespace {

//! [ms] the arm may still move after a hold ends (the bound).
constexpr int kStopWithinMs = 300;

//! A session, its arm, and a hold jogging the spoon up, all on the emulated clock.
struct JogBench
{
    JogBench()
        : session(bench.link, bench.model)
        , hold(HoldJog::Hooks{[this] { return step(); }, [this] { return !session.moveQueued(); },
                              [this] { session.dropQueuedMove(); }},
               [this] { return qint64(bench.robot->nowMs()); })
    {
        bench.everyMs = [this] {
            if (bench.robot->nowMs() % kHoldTickMs == 0)
                hold.tick();
        };
    }
    bool step()
    {
        Result<JointVector> next = jogSpoon(bench.model, targetDeg, JogDirection::Up, kHoldStepMm);
        if (!next || !session.moveTo(*next).ok())
            return false;
        targetDeg = *next;
        ++steps;
        return true;
    }
    //! Holds for `ms`, refreshing every `refreshMs` (what a key's auto-repeat does).
    void holdFor(int ms, int refreshMs)
    {
        for (int t = 0; t < ms; t += refreshMs) {
            bench.run(refreshMs);
            hold.refresh();
        }
    }
    //! [ms] after now until the commanded pose last changed, watched for `watchMs`.
    int lastChangeWithinMs(int watchMs)
    {
        JointVector seen = bench.robot->commandedDeg();
        int lastChange = 0;
        for (int t = 1; t <= watchMs; ++t) {
            bench.run(1);
            if (bench.robot->commandedDeg() != seen) {
                seen = bench.robot->commandedDeg();
                lastChange = t;
            }
        }
        return lastChange;
    }
    double tipZMm() const { return FkSolverDh(bench.model).jntToSpoon(bench.robot->commandedDeg()).tipMm.z(); }

    test::SimBench bench;
    FeedingSession session;
    HoldJog hold;
    JointVector targetDeg = test::taughtProfile().mouthDeg.value();
    int steps = 0;
};

} // namespace

class TestHoldJog : public QObject
{
    Q_OBJECT

private slots:
    void deadmanAndPacingOnAFakeClock()
    {
        qint64 nowMs = 0;
        int steps = 0;
        int dropped = 0;
        bool ready = false;
        HoldJog hold(HoldJog::Hooks{[&] { ++steps; return true; }, [&] { return ready; }, [&] { ++dropped; }},
                     [&] { return nowMs; });
        QSignalSpy ended(&hold, &HoldJog::holdEnded);
        hold.press();
        QCOMPARE(steps, 1); // the first step at once
        hold.tick();
        QCOMPARE(steps, 1); // the arm is not ready: no step piles up
        ready = true;
        nowMs = 40;
        hold.tick();
        QCOMPARE(steps, 2);
        hold.refresh();
        nowMs = 40 + kHoldDeadmanMs;
        hold.tick();
        QVERIFY(hold.holding()); // exactly the deadman: still held, and the arm was ready
        QCOMPARE(steps, 3);
        nowMs += 1;
        hold.tick();
        QVERIFY(!hold.holding());
        QCOMPARE(ended.count(), 1);
        QCOMPARE(ended.at(0).at(0).toBool(), true); // lost
        QCOMPARE(dropped, 1);
        hold.tick();
        QCOMPARE(steps, 3); // nothing after the end

        hold.press();
        hold.release();
        QCOMPARE(ended.count(), 2);
        QCOMPARE(ended.at(1).at(0).toBool(), false);
        QCOMPARE(dropped, 2);
        hold.refresh(); // a late refresh does not revive it
        nowMs += 10;
        hold.tick();
        QCOMPARE(steps, 4); // the press's own step, nothing after the release
    }

    void refusedStepEndsTheHold()
    {
        qint64 nowMs = 0;
        HoldJog hold(HoldJog::Hooks{[] { return false; }, [] { return true; }, [] {}}, [&] { return nowMs; });
        QSignalSpy ended(&hold, &HoldJog::holdEnded);
        hold.press();
        QVERIFY(!hold.holding());
        QCOMPARE(ended.count(), 1);
    }

    void heldJogMovesAndStopsOnRelease_data()
    {
        QTest::addColumn<bool>("lostRelease");
        QTest::newRow("released") << false;
        QTest::newRow("release lost") << true;
    }

    void heldJogMovesAndStopsOnRelease()
    {
        QFETCH(bool, lostRelease);
        JogBench j;
        QVERIFY(j.bench.connect());
        QVERIFY(j.session.moveTo(j.targetDeg).ok()); // start at the taught mouth
        QVERIFY(j.bench.runUntil([&] { return j.session.state() == SessionState::Ready; }, 20000));
        const double startZMm = j.tipZMm();
        QSignalSpy ended(&j.hold, &HoldJog::holdEnded);
        j.hold.press();
        j.holdFor(3000, 40);
        QVERIFY(j.hold.holding());
        QVERIFY2(j.tipZMm() - startZMm > 10.0, qPrintable(QString::number(j.tipZMm() - startZMm)));
        if (!lostRelease)
            j.hold.release();
        // The hand is gone: released, or its refreshes stopped without a release.
        const int lastChangeMs = j.lastChangeWithinMs(2000);
        QCOMPARE(ended.count(), 1);
        QCOMPARE(ended.at(0).at(0).toBool(), lostRelease);
        QVERIFY2(lastChangeMs <= kStopWithinMs, qPrintable(QString::number(lastChangeMs)));
        QCOMPARE(j.session.state(), SessionState::Ready);
        qInfo("%s: %d steps of %.0f mm, the arm stopped %d ms after the last sign of the hand",
              lostRelease ? "lost release" : "release", j.steps, kHoldStepMm, lastChangeMs);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestHoldJog)
#include "tst_holdjog.moc"
