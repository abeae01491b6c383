// The way back after a STOP, on the real main window and the stepped simulated robot: a stop
// at the bowl, in transit or at the mouth, then Clear stop, offers Take the spoon back and Go
// home instead of Feed (Take the spoon back has the focus). Each, planned by the cycle planner
// and run by the session like Feed, ends with the arm at home: from the mouth Take the spoon
// back first retreats along the approach line, from the bowl it first lifts straight up out of
// the food.

#include "caregiver/caregiverscreen.h"
#include "common/testmain.h"
#include "feedhelpers.h"
#include "kinematics/fksolverdh.h"
#include "stopbar.h"

#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>

using namespace spoonbot;
using session::SessionState;

namespace {

const QString kTakeBack = QStringLiteral("Take the spoon back");
const QString kGoHome = QStringLiteral("Go home");
//! Approach distance and dip depth of the example profile [mm].
constexpr double kApproachMm = 30.0;
constexpr double kDipMm = 20.0;

//! Largest distance [mm] of the tip from the straight line between its ends, over a segment.
double offLineMm(const JointPlan &plan, const PlanSegment &segment, const FkSolverDh &fk)
{
    const Eigen::Vector3d a = fk.jntToSpoon(plan.at(segment.startS).q).tipMm;
    const Eigen::Vector3d u = (fk.jntToSpoon(plan.at(segment.startS + segment.durationS).q).tipMm - a).normalized();
    double worst = 0.0;
    for (int k = 0; k <= 50; ++k) {
        const Eigen::Vector3d d = fk.jntToSpoon(plan.at(segment.startS + segment.durationS * k / 50.0).q).tipMm - a;
        worst = std::max(worst, (d - d.dot(u) * u).norm());
    }
    return worst;
}

} // namespace

class TestRecovery : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void wayBackAfterStopEndsAtHome_data()
    {
        QTest::addColumn<QString>("stopIn"); // a planner phase, or "mouth": waiting for Done
        QTest::addColumn<QString>("action");
        QTest::addColumn<QString>("firstPhase");
        QTest::newRow("in the bowl, Take the spoon back") << QStringLiteral("scoop") << kTakeBack << QStringLiteral("lift");
        QTest::newRow("in the bowl, Go home") << QStringLiteral("scoop") << kGoHome << QStringLiteral("return");
        QTest::newRow("in transit, Take the spoon back") << QStringLiteral("transit") << kTakeBack << QStringLiteral("return");
        QTest::newRow("in transit, Go home") << QStringLiteral("transit") << kGoHome << QStringLiteral("return");
        QTest::newRow("at the mouth, Take the spoon back") << QStringLiteral("mouth") << kTakeBack << QStringLiteral("retreat");
        QTest::newRow("at the mouth, Go home") << QStringLiteral("mouth") << kGoHome << QStringLiteral("return");
    }

    void wayBackAfterStopEndsAtHome()
    {
        QFETCH(QString, stopIn);
        QFETCH(QString, action);
        QFETCH(QString, firstPhase);
        test::ExampleBench bench;
        QVERIFY(bench.installed);
        QVERIFY(bench.showWindow());
        CaregiverScreen *screen = bench.window->caregiver();
        StopBar *bar = bench.window->stopBar();
        session::FeedingSession &session = bench.context.session();
        session::UserProfile profile = *session.profile();
        profile.parameters.dwellS = 0.0; // wait at the mouth for Done
        session.setProfile(profile);
        const JointVector homeDeg = *profile.homeDeg;
        QVERIFY(bench.connect());
        QString playing; // the planner phase of the last setpoint played
        QObject listener;
        connect(&bench.context.link(), &link::RobotLink::progress, &listener,
                [&](double, double, const QString &phase) { playing = phase; });

        QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
        if (stopIn == QStringLiteral("mouth"))
            QVERIFY(bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, test::kCycleBudgetMs));
        else
            QVERIFY(bench.runUntil([&] { return playing == stopIn; }, test::kCycleBudgetMs));
        bench.run(150);
        QTest::mouseClick(bar->stopButton(), Qt::LeftButton);
        bench.run(1000);
        QVERIFY(test::maxDistanceDeg(bench.robot->actualDeg(), homeDeg) > 1.0);
        auto *takeBack = test::findNamed<QPushButton>(screen, kTakeBack);
        auto *goHome = test::findNamed<QPushButton>(screen, kGoHome);
        QVERIFY(takeBack && goHome);
        QVERIFY(!takeBack->isVisible()); // not before the stop is cleared

        QTest::mouseClick(bar->clearButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Ready; }, 2000));
        QVERIFY(!screen->feedButton()->isVisible());
        QVERIFY(takeBack->isVisible() && goHome->isVisible());
        QCOMPARE(QApplication::focusWidget(), takeBack);
        QCOMPARE(screen->reasonLabel()->text(),
                 QStringLiteral("The spoon did not get back home after the stop. Take the spoon back or send it home first."));

        QSignalSpy finished(&session, &session::FeedingSession::cycleFinished);
        if (action == kTakeBack)
            QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
        else
            QTest::mouseClick(goHome, Qt::LeftButton);
        QCOMPARE(session.state(), SessionState::Moving);
        const JointPlan plan = session.cyclePlan();
        QCOMPARE(QString::fromStdString(plan.segments().front().phase), firstPhase);
        QCOMPARE(QString::fromStdString(plan.segments().back().phase), QStringLiteral("return"));
        const FkSolverDh fk(bench.context.config().model());
        const PlanSegment &out = plan.segments().front();
        const Eigen::Vector3d fromMm = fk.jntToSpoon(plan.at(0.0).q).tipMm;
        const Eigen::Vector3d clearMm = fk.jntToSpoon(plan.at(out.durationS).q).tipMm;
        if (firstPhase == QStringLiteral("retreat")) {
            QVERIFY(offLineMm(plan, out, fk) < 0.05);
            QVERIFY(std::abs((clearMm - fromMm).norm() - kApproachMm) < 0.1); // back to the approach start
        } else if (firstPhase == QStringLiteral("lift")) {
            QVERIFY(offLineMm(plan, out, fk) < 0.05);
            QVERIFY((clearMm - fromMm).head<2>().norm() < 0.05); // straight up
            QVERIFY(std::abs(clearMm.z() - fromMm.z() - kDipMm) < 0.1); // out of the food
        }

        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, 2 * test::kCycleBudgetMs));
        QCOMPARE(session.state(), SessionState::Ready);
        bench.run(500); // the lagging servos settle
        QVERIFY(test::maxDistanceDeg(bench.robot->actualDeg(), homeDeg) < 0.1);
        QVERIFY(screen->feedButton()->isVisible() && screen->feedButton()->isEnabled());
        QVERIFY(!takeBack->isVisible() && !goHome->isVisible());
        QCOMPARE(QApplication::focusWidget(), screen->feedButton());
    }
};

SPOONBOT_TEST_MAIN_GUI(TestRecovery)
#include "tst_recovery.moc"
