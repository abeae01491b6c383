// Every motion source passes the link's one gate: Feed, a Teach jog and the Engineering
// screen's Run each get the gate's refusal on their own screen, and nothing moves. The link
// is given a jerk limit the session does not plan for, so only the gate can refuse.

#include "common/testmain.h"
#include "feedhelpers.h"
#include "guibench.h"

#include "caregiver/caregiverscreen.h"
#include "engineering/engineeringscreen.h"
#include "messageline.h"
#include "teach/teachscreen.h"

#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>

using namespace spoonbot;

namespace {

//! [deg/s^3] far below what any of the session's plans needs.
constexpr double kTinyJerkDegS3 = 1.0;

} // namespace

class TestOneGate : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void everySourceIsRefusedByTheGate_data()
    {
        QTest::addColumn<QString>("source");
        QTest::newRow("Feed") << "feed";
        QTest::newRow("Teach jog") << "teach";
        QTest::newRow("Engineering run") << "engineering";
    }

    void everySourceIsRefusedByTheGate()
    {
        QFETCH(QString, source);
        test::ExampleBench bench;
        QVERIFY(bench.installed);
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        RobotModel strict = bench.context.config().model();
        for (JointLimits &limits : strict.limits)
            limits.maxJerkDegS3 = kTinyJerkDegS3;
        bench.context.link().setModel(strict);
        QVERIFY(bench.runUntil([&] { return bench.context.link().state() == link::LinkState::Ready; }, 1000));
        QSignalSpy rejected(&bench.context.link(), &link::RobotLink::errorOccurred);
        const JointVector before = bench.robot->commandedDeg();

        QString shown;
        if (source == QLatin1String("feed")) {
            CaregiverScreen *screen = bench.window->caregiver();
            QVERIFY(screen->feedButton()->isEnabled());
            QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
            shown = screen->reasonLabel()->toolTip();
        } else if (source == QLatin1String("teach")) {
            bench.window->showScreen(bench.window->teach());
            auto *up = test::findNamed<QPushButton>(bench.window->teach(), QStringLiteral("Spoon Up"));
            QVERIFY(up);
            QTest::mouseClick(up, Qt::LeftButton);
            shown = bench.window->teach()->messageLine()->detailsLabel()->text();
        } else {
            EngineeringScreen *engineering = bench.window->engineering();
            bench.window->showScreen(engineering);
            engineering->applyTableVIIPreset();
            QTest::mouseClick(test::findNamed<QPushButton>(engineering, QStringLiteral("Run the chosen curve on the robot")),
                              Qt::LeftButton);
            shown = engineering->statusText();
        }
        QVERIFY2(shown.contains(QStringLiteral("jerk")) && shown.contains(QStringLiteral("exceeds the limit 1 deg/s^3")),
                 qPrintable(shown));
        QCOMPARE(rejected.count(), 1);
        QCOMPARE(rejected.at(0).at(0).value<link::LinkError>().kind, link::LinkErrorKind::PlanRejected);
        bench.run(500);
        QCOMPARE(bench.context.link().state(), link::LinkState::Ready);
        QCOMPARE(bench.robot->commandedDeg(), before);
    }
};

SPOONBOT_TEST_MAIN_GUI(TestOneGate)
#include "tst_onegate.moc"
