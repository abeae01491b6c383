// FeedingSession on the simulated robot, stepped on an emulated clock: a whole cycle with
// its phases in order, waiting for Done, Feed's plain reasons, STOP latching and the way home
// after it, teach moves.

#include "common/testmain.h"
#include "core/link/simbench.h"
#include "sessionposes.h"
#include "session/feedingsession.h"
#include "trajectory/planner.h"

#include <QSignalSpy>

using namespace spoonbot;
using namespace spoonbot::session;

namespace {

//! Emulated time a whole gentle cycle needs at most [ms].
constexpr int kCycleBudgetMs = 120000;

double maxDistanceDeg(const JointVector &a, const JointVector &b) { return (a - b).cwiseAbs().maxCoeff(); }

} // namespace

class TestFeedingSession : public QObject
{
    Q_OBJECT

private slots:
    void wholeCycleRunsWithPhasesInOrder_data()
    {
        QTest::addColumn<double>("dwellS");
        QTest::addColumn<int>("preset");
        QTest::newRow("wait for Done, gentle") << 0.0 << int(SpeedPreset::Gentle);
        QTest::newRow("dwell 1 s, normal") << 1.0 << int(SpeedPreset::Normal);
    }

    void wholeCycleRunsWithPhasesInOrder()
    {
        QFETCH(double, dwellS);
        QFETCH(int, preset);
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        QCOMPARE(session.state(), SessionState::Ready);
        UserProfile profile = test::taughtProfile();
        profile.parameters.dwellS = dwellS;
        profile.parameters.preset = static_cast<SpeedPreset>(preset);
        session.setProfile(profile);
        QCOMPARE(session.feedBlockedReason(0), QString());

        std::vector<CaregiverPhase> phases;
        std::vector<double> progress;
        connect(&session, &FeedingSession::phaseChanged, this, [&](CaregiverPhase p) { phases.push_back(p); });
        connect(&session, &FeedingSession::progressChanged, this, [&](double f) { progress.push_back(f); });
        QSignalSpy finished(&session, &FeedingSession::cycleFinished);

        const VoidResult fed = session.feed(0);
        QVERIFY2(fed.ok(), fed.ok() ? "" : fed.error().message.c_str());
        QCOMPARE(session.state(), SessionState::Moving);
        if (dwellS == 0.0) {
            QVERIFY(bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, kCycleBudgetMs));
            QCOMPARE(session.phase(), CaregiverPhase::Waiting);
            // The command holds at the mouth as long as it takes; once the lagging servos have
            // settled (on whole pulses), the spoon does not move.
            const JointVector commanded = bench.robot->commandedDeg();
            bench.run(500);
            const JointVector atMouth = bench.robot->actualDeg();
            bench.run(2500);
            QCOMPARE(session.state(), SessionState::WaitingForDone);
            QCOMPARE(bench.robot->commandedDeg(), commanded);
            QVERIFY2(maxDistanceDeg(bench.robot->actualDeg(), atMouth) < 0.01,
                     qPrintable(QString::number(maxDistanceDeg(bench.robot->actualDeg(), atMouth))));
            QVERIFY(!session.feedBlockedReason(0).isEmpty());
            session.done();
        }
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, kCycleBudgetMs));
        QCOMPARE(session.state(), SessionState::Ready);

        const std::vector<CaregiverPhase> expected{CaregiverPhase::ToBowl,  CaregiverPhase::Scooping,
                                                   CaregiverPhase::ToMouth, CaregiverPhase::Waiting,
                                                   CaregiverPhase::Returning, CaregiverPhase::Done};
        QCOMPARE(phases, expected);
        QVERIFY(progress.size() > 20);
        QVERIFY(std::is_sorted(progress.begin(), progress.end()));
        QCOMPARE(progress.back(), 1.0);
        bench.run(500); // let the lagging servos settle
        QVERIFY(maxDistanceDeg(bench.robot->actualDeg(), *profile.homeDeg) < 0.1);
    }

    void feedSaysWhyItCannotRun()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(session.feedBlockedReason(0).contains(QStringLiteral("not connected")));
        QVERIFY(bench.connect());
        QCOMPARE(session.feedBlockedReason(0), QStringLiteral("Choose or create a user profile on the Teach screen."));
        QCOMPARE(session.feed(0).error().code, ErrorCode::Infeasible);
        QCOMPARE(bench.link.state(), link::LinkState::Ready); // nothing was sent

        UserProfile profile = test::taughtProfile();
        profile.mouthDeg.reset();
        session.setProfile(profile);
        QCOMPARE(session.feedBlockedReason(0), QStringLiteral("Not taught yet: mouth. Teach it on the Teach screen."));
        QCOMPARE(session.feedBlockedReason(3),
                 QStringLiteral("Not taught yet: bowl 4, mouth. Teach it on the Teach screen."));
        QCOMPARE(session.feed(3).error().code, ErrorCode::Infeasible);
        QCOMPARE(bench.link.state(), link::LinkState::Ready); // nothing was sent

        session.setProfile(test::taughtProfile());
        session.stop();
        QVERIFY(session.feedBlockedReason(0).startsWith(QStringLiteral("Stopped")));
    }

    void stopDuringCycleHoldsAndLatches()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        session.setProfile(test::taughtProfile());
        QVERIFY(session.feed(0).ok());
        bench.run(1500);
        QCOMPARE(session.state(), SessionState::Moving);

        session.stop();
        QCOMPARE(session.state(), SessionState::Stopped);
        const JointVector commanded = bench.robot->commandedDeg();
        bench.run(1000); // the servos' own lag settles
        const JointVector held = bench.robot->actualDeg();
        QVERIFY(maxDistanceDeg(held, commanded) < 0.05);
        QVERIFY(maxDistanceDeg(held, *test::taughtProfile().homeDeg) > 1.0); // it was on its way
        bench.run(3000);
        QVERIFY2(maxDistanceDeg(bench.robot->actualDeg(), held) < 0.01,
                 qPrintable(QString::number(maxDistanceDeg(bench.robot->actualDeg(), held))));
        QCOMPARE(session.state(), SessionState::Stopped);
        QVERIFY(session.stopLatched());
        QVERIFY(!session.feed(0).ok());
        QVERIFY(!session.moveTo(held).ok());

        session.clearStop();
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Ready; }, 2000));
        // Feed waits until the spoon is brought home; then the next cycle starts there.
        QVERIFY(session.needsWayBack());
        QVERIFY(session.feedBlockedReason(0).startsWith(QStringLiteral("The spoon did not get back home")));
        QVERIFY(!session.feed(0).ok());
        QVERIFY(session.goHome().ok());
        QCOMPARE(session.cyclePlan().segments().front().phase, std::string("return"));
        // A STOP on the way home leaves the spoon out again: the way back is offered again.
        bench.run(500);
        session.stop();
        bench.run(1000);
        QVERIFY(maxDistanceDeg(bench.robot->actualDeg(), *test::taughtProfile().homeDeg) > 1.0);
        session.clearStop();
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Ready; }, 2000));
        QVERIFY(session.needsWayBack());
        QSignalSpy finished(&session, &FeedingSession::cycleFinished);
        QVERIFY(session.goHome().ok());
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, kCycleBudgetMs));
        QVERIFY(!session.needsWayBack());
        QVERIFY(session.feed(0).ok());
        QCOMPARE(session.cyclePlan().segments().front().phase, std::string("to_bowl"));
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, kCycleBudgetMs));
    }

    // Stopped at the mouth, the spoon is taken back along the approach line; stopped again on
    // the joint leg home, it is no longer at the mouth: the next way back goes straight home.
    void secondStopOnTheWayBackIsWhereTheSpoonIsNow()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        UserProfile profile = test::taughtProfile();
        profile.parameters.dwellS = 0.0;
        session.setProfile(profile);
        QVERIFY(session.feed(0).ok());
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, kCycleBudgetMs));
        const auto stopAndClear = [&] {
            session.stop();
            bench.run(1000);
            session.clearStop();
            return bench.runUntil([&] { return session.state() == SessionState::Ready; }, 2000);
        };
        QVERIFY(stopAndClear());
        QVERIFY(session.takeSpoonBack().ok());
        const std::vector<PhaseSpan> back = session.cyclePlan().phases();
        QCOMPARE(back.front().phase, std::string("retreat"));
        QCOMPARE(back.back().phase, std::string("return"));
        bench.run(static_cast<int>(1000.0 * back.back().startS) + 500); // on the joint leg home
        QCOMPARE(session.state(), SessionState::Moving);
        QVERIFY(stopAndClear());
        QVERIFY(session.needsWayBack());
        QVERIFY(session.takeSpoonBack().ok());
        QCOMPARE(session.cyclePlan().segments().front().phase, std::string("return"));
    }

    // A teach move runs a quintic at a quarter of every rate limit: it takes that plan's time.
    // Joint 1 turns 90 deg, far enough for the velocity limit to set the time.
    void teachMovesRunAtAQuarterOfTheLimits()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        const JointVector target = (JointVector() << 180.0, 60.0, 30.0, 10.0, -60.0).finished();
        TrajectoryInput slow;
        slow.startDeg = bench.model.homeDeg;
        slow.goalDeg = target;
        slow.profile = *parseProfile("quintic");
        slow.limits = bench.model.limits;
        for (JointLimits &l : slow.limits) {
            l.maxVelocityDegS *= 0.25;
            l.maxAccelDegS2 *= 0.25;
            l.maxJerkDegS3 *= 0.25;
        }
        const double expectedMs = 1000.0 * planTrajectory(slow)->durationS();
        QVERIFY(expectedMs > 500.0);
        QSignalSpy moved(&session, &FeedingSession::moveFinished);
        const std::uint32_t startMs = bench.robot->nowMs();
        QVERIFY(session.moveTo(target).ok());
        QVERIFY(bench.runUntil([&] { return moved.count() == 1; }, 30000));
        const double tookMs = bench.robot->nowMs() - startMs;
        QVERIFY2(tookMs >= expectedMs && tookMs < expectedMs + 1000.0,
                 qPrintable(QStringLiteral("%1 ms for a %2 ms plan").arg(tookMs).arg(expectedMs)));
    }

    void teachMovesFollowTheNewestTarget()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        QSignalSpy moved(&session, &FeedingSession::moveFinished);
        const JointVector a = (JointVector() << 80.0, 80.0, 10.0, 0.0, -90.0).finished();
        const JointVector b = (JointVector() << 100.0, 70.0, 20.0, 5.0, -95.0).finished();
        const JointVector c = (JointVector() << 95.0, 75.0, 15.0, 5.0, -90.0).finished();
        QVERIFY(session.moveTo(a).ok());
        QVERIFY(session.moveTo(b).ok()); // queued
        QVERIFY(session.moveTo(c).ok()); // replaces b
        QVERIFY(bench.runUntil([&] { return moved.count() == 1; }, 30000));
        bench.run(500);
        QVERIFY(maxDistanceDeg(bench.robot->actualDeg(), c) < 0.05);
        QCOMPARE(session.state(), SessionState::Ready);

        JointVector outside = c;
        outside[2] = 95.0;
        const VoidResult refused = session.moveTo(outside);
        QCOMPARE(refused.error().code, ErrorCode::JointLimit);
        QCOMPARE(refused.error().joint, 2);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestFeedingSession)
#include "tst_feedingsession.moc"
