// Rest on the simulated robot: it parks the arm gently at the taught rest pose (else home),
// Feed from the rest resumes the meal (to home first when the rest pose is elsewhere), and
// Rest is refused while the arm is busy or the spoon is not home after a stop.

#include "common/testmain.h"
#include "core/link/simbench.h"
#include "sessionposes.h"
#include "session/feedingsession.h"

#include <QSignalSpy>

using namespace spoonbot;
using namespace spoonbot::session;

namespace {

constexpr int kCycleBudgetMs = 120000;

double maxDistanceDeg(const JointVector &a, const JointVector &b) { return (a - b).cwiseAbs().maxCoeff(); }

UserProfile quickProfile(const std::optional<JointVector> &restDeg)
{
    UserProfile p = test::taughtProfile();
    p.parameters.dwellS = 1.0; // the cycle comes back by itself
    p.parameters.preset = SpeedPreset::Normal;
    p.restDeg = restDeg;
    return p;
}

} // namespace

class TestRest : public QObject
{
    Q_OBJECT

private slots:
    void restParksTheArmAndFeedResumes_data()
    {
        QTest::addColumn<bool>("taughtRest");
        QTest::addColumn<QString>("firstPhase"); // of the next Feed's plan
        QTest::newRow("at home") << false << QStringLiteral("to_bowl");
        QTest::newRow("at the taught rest pose") << true << QStringLiteral("to_home");
    }

    void restParksTheArmAndFeedResumes()
    {
        QFETCH(bool, taughtRest);
        QFETCH(QString, firstPhase);
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        const JointVector awayDeg = (JointVector() << 150.0, 100.0, -10.0, 0.0, -90.0).finished();
        const UserProfile profile = quickProfile(taughtRest ? std::optional<JointVector>(awayDeg) : std::nullopt);
        session.setProfile(profile);
        QSignalSpy resting(&session, &FeedingSession::restingChanged);
        QSignalSpy finished(&session, &FeedingSession::cycleFinished);
        QVERIFY(session.feed(0).ok());
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, kCycleBudgetMs));

        QVERIFY(session.rest().ok());
        QVERIFY(session.resting());
        QCOMPARE(resting.count(), 1);
        QCOMPARE(resting.at(0).at(0).toBool(), true);
        QCOMPARE(session.state(), taughtRest ? SessionState::Moving : SessionState::Ready);
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Ready; }, kCycleBudgetMs));
        bench.run(500); // the lagging servos settle
        const JointVector parkedDeg = taughtRest ? awayDeg : *profile.homeDeg;
        QVERIFY2(maxDistanceDeg(bench.robot->actualDeg(), parkedDeg) < 0.1,
                 qPrintable(QString::number(maxDistanceDeg(bench.robot->actualDeg(), parkedDeg))));
        QVERIFY(session.rest().ok()); // again: already there, no second signal
        QCOMPARE(resting.count(), 1);
        QCOMPARE(session.feedBlockedReason(0), QString()); // Feed is Continue meal

        QVERIFY(session.feed(0).ok());
        QVERIFY(!session.resting());
        QCOMPARE(resting.count(), 2);
        QCOMPARE(resting.at(1).at(0).toBool(), false);
        QCOMPARE(QString::fromStdString(session.cyclePlan().segments().front().phase), firstPhase);
        QVERIFY(bench.runUntil([&] { return finished.count() == 2; }, kCycleBudgetMs));
    }

    void restIsRefusedWhileBusyOrAwayFromHome()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(session.rest().error().code == ErrorCode::Infeasible); // not connected
        QVERIFY(bench.connect());
        QCOMPARE(session.rest().error().message, std::string("Teach home (or a rest pose) first."));
        session.setProfile(quickProfile(std::nullopt));
        QVERIFY(session.feed(0).ok());
        bench.run(1500);
        QCOMPARE(session.rest().error().code, ErrorCode::Infeasible); // moving
        session.stop();
        bench.run(500);
        session.clearStop();
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Ready; }, 2000));
        QVERIFY(session.needsWayBack());
        const VoidResult refused = session.rest();
        QCOMPARE(refused.error().code, ErrorCode::Infeasible);
        QVERIFY(QString::fromStdString(refused.error().message).startsWith(QStringLiteral("The spoon did not get back home")));
        QVERIFY(!session.resting());
    }
};

SPOONBOT_TEST_MAIN_CORE(TestRest)
#include "tst_rest.moc"
