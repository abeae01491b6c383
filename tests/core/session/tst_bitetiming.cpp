// Bite timing at the mouth on the simulated robot: wait N s returns by itself and ignores
// Done, wait N s unless Done returns at Done, extra time lengthens the wait, wait for Done
// waits. Times are measured on the emulated clock from arrival to the retreat's start.

#include "common/testmain.h"
#include "core/link/simbench.h"
#include "sessionposes.h"
#include "session/feedingsession.h"

#include <QSignalSpy>

using namespace spoonbot;
using namespace spoonbot::session;

namespace {

constexpr int kCycleBudgetMs = 120000;
//! One STATUS period [s]: the resolution of a timed wait, plus the link's reaction.
constexpr double kWaitToleranceS = 0.15;

} // namespace

class TestBiteTiming : public QObject
{
    Q_OBJECT

private slots:
    void mouthWaitEndsWhenItShould_data()
    {
        QTest::addColumn<double>("dwellS");
        QTest::addColumn<bool>("doneEndsWait");
        QTest::addColumn<int>("doneAtMs");     //!< [ms] after arrival; -1 = never pressed
        QTest::addColumn<int>("extraAtMs");    //!< [ms] after arrival, +5 s; -1 = none
        QTest::addColumn<double>("expectedS"); //!< [s] at the mouth
        QTest::newRow("wait 2 s") << 2.0 << false << -1 << -1 << 2.0;
        QTest::newRow("wait 2 s, Done is ignored") << 2.0 << false << 500 << -1 << 2.0;
        QTest::newRow("wait 4 s unless Done, Done at 1 s") << 4.0 << true << 1000 << -1 << 1.0;
        QTest::newRow("wait 4 s unless Done, no Done") << 4.0 << true << -1 << -1 << 4.0;
        QTest::newRow("wait 2 s, extra time") << 2.0 << false << -1 << 1000 << 7.0;
        QTest::newRow("wait 4 s unless Done, extra time, then Done") << 4.0 << true << 6000 << 1000 << 6.0;
        QTest::newRow("wait for Done, Done at 12 s") << 0.0 << false << 12000 << -1 << 12.0;
    }

    void mouthWaitEndsWhenItShould()
    {
        QFETCH(double, dwellS);
        QFETCH(bool, doneEndsWait);
        QFETCH(int, doneAtMs);
        QFETCH(int, extraAtMs);
        QFETCH(double, expectedS);
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        UserProfile profile = test::taughtProfile();
        profile.parameters.preset = SpeedPreset::Normal;
        profile.parameters.dwellS = dwellS;
        profile.doneEndsWait = doneEndsWait;
        session.setProfile(profile);
        QSignalSpy ticks(&session, &FeedingSession::mouthWaitTicked);
        QVERIFY(session.feed(0).ok());
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, kCycleBudgetMs));
        const std::uint32_t arrivedMs = bench.robot->nowMs();
        QCOMPARE(session.mouthWaitLeftS().has_value(), dwellS > 0.0);
        QCOMPARE(session.doneAllowed(), dwellS == 0.0 || doneEndsWait);
        bool extended = false;
        const bool returned = bench.runUntil([&] {
            const int atMs = int(bench.robot->nowMs() - arrivedMs);
            if (atMs == doneAtMs)
                session.done();
            if (atMs == extraAtMs)
                extended = session.extendMouthWait(5.0);
            return session.state() != SessionState::WaitingForDone;
        }, 20000);
        QCOMPARE(returned, expectedS < 20.0);
        QCOMPARE(extended, extraAtMs >= 0);
        const double atMouthS = (bench.robot->nowMs() - arrivedMs) / 1000.0;
        QVERIFY2(std::abs(atMouthS - expectedS) < kWaitToleranceS, qPrintable(QString::number(atMouthS)));
        QCOMPARE(session.phase(), CaregiverPhase::Returning);
        QVERIFY(!session.mouthWaitLeftS());
        QVERIFY(!session.extendMouthWait(5.0)); // nothing to lengthen on the way back
        if (dwellS > 0.0)
            QVERIFY(ticks.count() >= int(expectedS * 10.0) - 2); // every STATUS, 100 ms apart
        QSignalSpy finished(&session, &FeedingSession::cycleFinished);
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, kCycleBudgetMs));
    }

    void stopDuringATimedWaitEndsIt()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        UserProfile profile = test::taughtProfile();
        profile.parameters.dwellS = 2.0;
        session.setProfile(profile);
        QVERIFY(session.feed(0).ok());
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, kCycleBudgetMs));
        session.stop();
        QVERIFY(!session.mouthWaitLeftS());
        bench.run(4000); // the wait's end passes: nothing moves
        QCOMPARE(session.state(), SessionState::Stopped);
        QCOMPARE(bench.link.state(), link::LinkState::Stopped);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestBiteTiming)
#include "tst_bitetiming.moc"
