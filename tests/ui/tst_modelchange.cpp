// One owner of the robot model: a change made on the Settings screen reaches every consumer —
// the feeding session, the link (and through CONFIG the firmware), the simulated robot, the
// Engineering screen's planner and joint ranges, Teach's jog panel and both 3D views.

#include "common/testmain.h"
#include "guibench.h"

#include "compare/comparisonmodel.h"
#include "engineering/compareinputspanel.h"
#include "engineering/engineeringscreen.h"
#include "link/wireconfig.h"
#include "settings/modeltable.h"
#include "settings/settingsscreen.h"
#include "teach/jogpanel.h"
#include "teach/teachscreen.h"
#include "view3d/armscene.h"
#include "view3d/armview3d.h"
#include "view3d/armviewport.h"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>

using namespace spoonbot;

namespace {

constexpr int kDhA = 0;        //!< DH table column a [mm]
constexpr int kLimitMin = 0;   //!< joint table column Min [deg]
constexpr int kLimitVel = 2;   //!< joint table column Velocity [deg/s]
constexpr int kZeroPulse = 5;  //!< joint table column Zero pulse [us]

QDoubleSpinBox *spinNamed(QWidget *root, const QString &accessibleName)
{
    for (QDoubleSpinBox *spin : root->findChildren<QDoubleSpinBox *>())
        if (spin->accessibleName() == accessibleName)
            return spin;
    return nullptr;
}

} // namespace

class TestModelChange : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { QFile::remove(SettingsScreen::robotFilePath()); }
    void cleanup() { QFile::remove(SettingsScreen::robotFilePath()); }

    void settingsChangeReachesEveryConsumer()
    {
        QTemporaryDir profiles;
        test::GuiBench bench(profiles.path());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        const double reachBeforeMm = bench.window->armView()->viewport()->sceneBuilder().reachMm();
        QSignalSpy reconfigured(&bench.context.link(), &link::RobotLink::reconfigured);

        SettingsScreen *settings = bench.window->settings();
        settings->dhTable()->item(1, kDhA)->setText(QStringLiteral("150.5"));
        settings->jointTable()->item(0, kLimitMin)->setText(QStringLiteral("-10"));
        settings->jointTable()->item(0, kLimitVel)->setText(QStringLiteral("41.5"));
        settings->jointTable()->item(2, kZeroPulse)->setText(QStringLiteral("1520"));
        QVERIFY2(settings->applyTable(), qPrintable(settings->messageLabel()->text()));

        const RobotModel &model = bench.context.config().model();
        QCOMPARE(model.dh[1].aMm, 150.5);
        QCOMPARE(bench.context.session().model().dh[1].aMm, 150.5);
        QCOMPARE(bench.context.link().model().limits[0].maxVelocityDegS, 41.5);
        QCOMPARE(bench.window->engineering()->comparison().robot().limits[0].minDeg, -10.0);
        QCOMPARE(bench.window->teach()->jogPanel()->jointSpin(0)->minimum(), -10.0);
        QCOMPARE(spinNamed(bench.window->engineering(), QStringLiteral("Start joint 1 [deg]"))->minimum(), -10.0);
        QCOMPARE(bench.window->armView()->viewport()->sceneBuilder().reachMm(), reachBeforeMm + 10.5);
        QCOMPARE(bench.window->teach()->armView()->viewport()->sceneBuilder().reachMm(), reachBeforeMm + 10.5);

        // The simulated arm is built like the file, and the firmware gets the new CONFIG.
        QVERIFY(bench.runUntil([&] { return bench.robot->model().calibration[2].zeroPulseUs == 1520.0; }, 50));
        QVERIFY(bench.runUntil([&] { return reconfigured.count() == 1; }, 1000));
        QCOMPARE(bench.context.link().state(), link::LinkState::Ready);
        for (int j = 0; j < kJointCount; ++j)
            QVERIFY2(bench.robot->firmwareJointConfig(j) == *toJointConfig(model, j), qPrintable(QString::number(j)));
        QCOMPARE(bench.robot->firmwareJointConfig(0).maxVelocityCdegS, 4150);
        QCOMPARE(bench.robot->firmwareJointConfig(2).zeroPulseUs, 1520);
    }

    void aChangeDuringAMoveReachesTheFirmwareAfterIt()
    {
        // The firmware refuses CONFIG while it moves: the link waits for the end of the plan.
        QTemporaryDir profiles;
        test::GuiBench bench(profiles.path());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        QSignalSpy reconfigured(&bench.context.link(), &link::RobotLink::reconfigured);
        JointVector target = bench.context.config().model().homeDeg;
        target[0] += 10.0;
        QVERIFY(bench.context.session().moveTo(target).ok());
        QVERIFY(bench.runUntil([&] { return bench.context.link().state() == link::LinkState::Running; }, 1000));

        RobotModel slower = bench.context.config().model();
        slower.limits[0].maxVelocityDegS = 33.0;
        QVERIFY(bench.context.config().setModel(slower).ok());
        QCOMPARE(bench.context.link().model().limits[0].maxVelocityDegS, 33.0);
        bench.run(200);
        QCOMPARE(reconfigured.count(), 0);
        QCOMPARE(bench.context.link().state(), link::LinkState::Running);
        QVERIFY(bench.runUntil([&] { return reconfigured.count() == 1; }, 20000));
        QCOMPARE(bench.robot->firmwareJointConfig(0).maxVelocityCdegS, 3300);
        QVERIFY((bench.robot->commandedDeg() - target).cwiseAbs().maxCoeff() < 0.01);
    }

    void anInvalidModelReachesNoOne()
    {
        QTemporaryDir profiles;
        test::GuiBench bench(profiles.path());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        const ModelSnapshot before = bench.context.config().snapshot();
        bench.window->settings()->jointTable()->item(0, kLimitVel)->setText(QStringLiteral("-5"));
        QVERIFY(!bench.window->settings()->applyTable());
        QCOMPARE(bench.context.config().snapshot(), before);
        QCOMPARE(bench.context.link().model().limits[0].maxVelocityDegS, before->limits[0].maxVelocityDegS);
        bench.run(100);
        QCOMPARE(bench.robot->firmwareJointConfig(0), *toJointConfig(*before, 0));
    }
};

SPOONBOT_TEST_MAIN_GUI(TestModelChange)
#include "tst_modelchange.moc"
