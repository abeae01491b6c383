// The 3D view's playback, offscreen: the scrubber drives the pose and the time label, a plan
// sets the tip path and ghosts, play runs to the end and stops, a live pose pauses playback,
// an invalid plan is refused.

#include "common/paperposes.h"
#include "common/testmain.h"

#include "robot/robotconfig.h"
#include "view3d/armscene.h"
#include "view3d/armview3d.h"
#include "view3d/armviewport.h"
#include "view3d/playbackbar.h"
#include "view3d/playbackclock.h"

#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QtTest/QtTest>

#include <cmath>

using namespace spoonbot;
using spoonbot::test::tableIIIGoal;
using spoonbot::test::tableIIIStart;

class TestView3dPlayback : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void cleanup();

    void scrubberMovesThePose_data();
    void scrubberMovesThePose();
    void playRunsToTheEndAndStops();
    void livePosePausesPlayback();
    void invalidPlanIsRefused();

private:
    RobotModel m_model;
    ArmView3D *m_view = nullptr;
};

void TestView3dPlayback::init()
{
    m_model = defaultRobotModel();
    m_view = new ArmView3D(m_model);
    m_view->resize(640, 480);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view));
}

void TestView3dPlayback::cleanup()
{
    delete m_view;
    m_view = nullptr;
}

void TestView3dPlayback::scrubberMovesThePose_data()
{
    QTest::addColumn<int>("scrubberSteps");
    QTest::addColumn<double>("timeS");
    QTest::addColumn<QString>("label");
    QTest::newRow("start") << 0 << 0.0 << "0.00 s / 6.00 s";
    QTest::newRow("1.5 s") << 150 << 1.5 << "1.50 s / 6.00 s";
    QTest::newRow("middle") << 300 << 3.0 << "3.00 s / 6.00 s";
    QTest::newRow("end") << 600 << 6.0 << "6.00 s / 6.00 s";
}

void TestView3dPlayback::scrubberMovesThePose()
{
    QFETCH(int, scrubberSteps);
    QFETCH(double, timeS);
    QFETCH(QString, label);
    // A straight joint-space move from Table III's start to its goal in 6 s.
    const JointVector a = tableIIIStart();
    const JointVector b = tableIIIGoal();
    const auto sampler = [a, b](double tS) { return JointVector(a + (tS / 6.0) * (b - a)); };
    QVERIFY(m_view->setPlan(6.0, sampler).ok());
    PlaybackBar *bar = m_view->playbackBar();
    QVERIFY(bar->isVisible());
    QCOMPARE(bar->scrubber()->maximum(), 600);
    QCOMPARE_LE((m_view->pose() - a).norm(), 1e-12); // a new plan shows its start

    bar->scrubber()->setValue(scrubberSteps == 0 ? 1 : 0); // make the next value a change
    bar->scrubber()->setValue(scrubberSteps);
    QCOMPARE_LE(std::abs(bar->clock()->timeS() - timeS), 1e-12);
    QCOMPARE_LE((m_view->pose() - sampler(timeS)).norm(), 1e-9);
    QCOMPARE(bar->timeLabel()->text(), label);

    // The tip path and ghosts come from the plan.
    const SceneInput &input = m_view->viewport()->input();
    const ArmSceneBuilder builder(m_model);
    QCOMPARE_LE((input.tipPathMm.front() - builder.tipMm(a)).norm(), 1e-9);
    QCOMPARE_LE((input.tipPathMm.back() - builder.tipMm(b)).norm(), 1e-9);
    QVERIFY(input.ghostStartDeg && input.ghostGoalDeg);
    QCOMPARE_LE((*input.ghostGoalDeg - b).norm(), 1e-12);

    m_view->clearPlan();
    QVERIFY(!bar->isVisible());
    QVERIFY(m_view->viewport()->input().tipPathMm.empty());
    QVERIFY(!m_view->viewport()->input().ghostStartDeg);
}

void TestView3dPlayback::playRunsToTheEndAndStops()
{
    const JointVector a = tableIIIStart();
    const JointVector b = tableIIIGoal();
    QVERIFY(m_view->setPlan(0.3, [a, b](double tS) { return JointVector(a + (tS / 0.3) * (b - a)); }).ok());
    PlaybackBar *bar = m_view->playbackBar();
    QCOMPARE(bar->playButton()->text(), QObject::tr("Play"));
    QTest::mouseClick(bar->playButton(), Qt::LeftButton);
    QVERIFY(bar->clock()->isPlaying());
    QCOMPARE(bar->playButton()->text(), QObject::tr("Pause"));
    // Wall-clock playback: wait for the end, however slow the machine is.
    QTRY_VERIFY_WITH_TIMEOUT(!bar->clock()->isPlaying(), 20000);
    QCOMPARE(bar->clock()->timeS(), 0.3);
    QCOMPARE_LE((m_view->pose() - b).norm(), 1e-9);
    QCOMPARE(bar->scrubber()->value(), bar->scrubber()->maximum());
    QCOMPARE(bar->playButton()->text(), QObject::tr("Play"));

    // Play at the end starts again from 0 s.
    QTest::mouseClick(bar->playButton(), Qt::LeftButton);
    QVERIFY(bar->clock()->isPlaying());
    QCOMPARE_LT(bar->clock()->timeS(), 0.3);
    bar->clock()->pause();
}

void TestView3dPlayback::livePosePausesPlayback()
{
    QVERIFY(m_view->setPlan(60.0, [](double tS) { return JointVector::Constant(tS); }).ok());
    m_view->playbackBar()->clock()->play();
    QVERIFY(m_view->playbackBar()->clock()->isPlaying());
    const JointVector live = tableIIIGoal();
    m_view->setPose(live);
    QVERIFY(!m_view->playbackBar()->clock()->isPlaying());
    QCOMPARE_LE((m_view->pose() - live).norm(), 0.0);
}

void TestView3dPlayback::invalidPlanIsRefused()
{
    const auto sampler = [](double) { return JointVector::Zero().eval(); };
    const VoidResult zero = m_view->setPlan(0.0, sampler);
    QVERIFY(!zero.ok());
    QCOMPARE(zero.error().code, ErrorCode::InvalidArgument);
    QVERIFY2(QString::fromStdString(zero.error().message).contains("duration is 0"), zero.error().message.c_str());
    QVERIFY(!m_view->setPlan(std::nan(""), sampler).ok());
    QVERIFY(!m_view->setPlan(2.0, ArmView3D::PlanSampler()).ok());
    QVERIFY(!m_view->playbackBar()->isVisible());
    QVERIFY(m_view->viewport()->input().tipPathMm.empty());
}

SPOONBOT_TEST_MAIN_GUI(TestView3dPlayback)
#include "tst_view3d_playback.moc"
