// The 3D view as a widget, offscreen: it renders the arm where the camera says, poses and
// ghosts change the pixels, the mouse and keys move the camera, the playback bar scrubs and
// plays a plan, and every control has an accessible name.

#include "common/testmain.h"

#include "robot/robotconfig.h"
#include "view3d/armscene.h"
#include "view3d/armview3d.h"
#include "view3d/armviewport.h"
#include "view3d/playbackbar.h"
#include "view3d/playbackclock.h"
#include "view3d/scenerenderer.h"

#include <QAbstractButton>
#include <QApplication>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QPushButton>
#include <QSlider>
#include <QtTest/QtTest>

using namespace spoonbot;

namespace {

constexpr int kViewWidthPx = 640;
constexpr int kViewHeightPx = 480;

JointVector tableIIIStart()
{
    JointVector q;
    q << -12.5, 120.0, 0.5, 0.5, -101.0;
    return q;
}

JointVector tableIIIGoal()
{
    JointVector q;
    q << 0.5, 76.0, -69.0, -6.0, 0.5;
    return q;
}

QImage render(ArmViewport &viewport)
{
    QImage image(viewport.size(), QImage::Format_ARGB32_Premultiplied);
    viewport.renderTo(image);
    return image;
}

int differingPixels(const QImage &a, const QImage &b)
{
    int count = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            count += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
    return count;
}

int colourDistance(QRgb a, const QColor &b)
{
    return std::abs(qRed(a) - b.red()) + std::abs(qGreen(a) - b.green()) + std::abs(qBlue(a) - b.blue());
}

void sendMouse(QWidget *target, QEvent::Type type, const QPoint &at, Qt::MouseButton button, Qt::MouseButtons buttons)
{
    QMouseEvent event(type, QPointF(at), QPointF(target->mapToGlobal(at)), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(target, &event);
}

} // namespace

class TestView3d : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void cleanup();

    void twoPosesRenderDifferentPixels();
    void spoonIsDrawnWhereTheCameraProjectsIt();
    void ghostsAndMarkersAreDrawn();
    void grabRendersOffscreen();
    void leftDragOrbitsWheelZoomsRightDragPans();
    void doubleClickHomeAndButtonResetTheView();
    void scrubberMovesThePose_data();
    void scrubberMovesThePose();
    void playRunsToTheEndAndStops();
    void livePosePausesPlayback();
    void invalidPlanIsRefused();
    void everyControlHasAnAccessibleName();

private:
    RobotModel m_model;
    ArmView3D *m_view = nullptr;
};

void TestView3d::init()
{
    m_model = defaultRobotModel();
    m_view = new ArmView3D(m_model);
    m_view->resize(kViewWidthPx, kViewHeightPx);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view));
}

void TestView3d::cleanup()
{
    delete m_view;
    m_view = nullptr;
}

void TestView3d::twoPosesRenderDifferentPixels()
{
    ArmViewport *viewport = m_view->viewport();
    m_view->setPose(tableIIIStart());
    const QImage first = render(*viewport);
    m_view->setPose(tableIIIStart());
    QCOMPARE(differingPixels(first, render(*viewport)), 0); // same pose, same frame
    m_view->setPose(tableIIIGoal());
    const QImage second = render(*viewport);
    QCOMPARE_GT(differingPixels(first, second), 500);
}

void TestView3d::spoonIsDrawnWhereTheCameraProjectsIt()
{
    // Looking down on the spoon from 400 mm, its bowl is large; sample 8 mm behind the tip on
    // the handle's axis, inside the bowl and clear of the handle's end.
    ArmViewport *viewport = m_view->viewport();
    const ArmSceneBuilder builder(m_model);
    const FkSolverDh fk(m_model);
    const JointVector qDeg = m_model.homeDeg;
    const SpoonPose spoon = fk.jntToSpoon(qDeg);
    const Eigen::Vector3d inBowlMm = spoon.tipMm - 8.0 * spoon.T_base_tool.linear().col(0);
    OrbitCamera camera = viewport->camera();
    camera.setView(spoon.tipMm, 400.0, 30.0, 80.0);
    viewport->setCamera(camera);
    m_view->setPose(qDeg);
    const ScreenPoint at = viewport->camera().project(inBowlMm);
    const QPoint px(qRound(at.xPx), qRound(at.yPx));
    QVERIFY(QRect(QPoint(0, 0), viewport->size()).contains(px));
    const QColor bowl = SceneRenderer::fillColour(SceneRole::SpoonBowl);
    QCOMPARE_LE(colourDistance(render(*viewport).pixel(px), bowl), 12);

    // Raise the arm away: the same pixel is no longer the spoon.
    JointVector raised = qDeg;
    raised[1] = 30.0;
    m_view->setPose(raised);
    QCOMPARE_GT(colourDistance(render(*viewport).pixel(px), bowl), 40);
}

void TestView3d::ghostsAndMarkersAreDrawn()
{
    ArmViewport *viewport = m_view->viewport();
    const QImage plain = render(*viewport);
    m_view->setGhosts(tableIIIStart(), tableIIIGoal());
    const QImage ghosts = render(*viewport);
    QCOMPARE_GT(differingPixels(plain, ghosts), 500);
    m_view->clearGhosts();
    QCOMPARE(differingPixels(plain, render(*viewport)), 0);

    const ArmSceneBuilder builder(m_model);
    m_view->setMarkers({builder.tipMm(tableIIIStart())}, builder.tipMm(tableIIIGoal()));
    QCOMPARE_GT(differingPixels(plain, render(*viewport)), 500);
}

void TestView3d::grabRendersOffscreen()
{
    const QImage first = m_view->grab().toImage();
    m_view->setPose(tableIIIGoal());
    const QImage second = m_view->grab().toImage();
    QCOMPARE(first.size(), QSize(kViewWidthPx, kViewHeightPx));
    QCOMPARE_GT(differingPixels(first, second), 500);
}

void TestView3d::leftDragOrbitsWheelZoomsRightDragPans()
{
    ArmViewport *viewport = m_view->viewport();
    const OrbitCamera before = viewport->camera();
    const QPoint start(200, 200);
    sendMouse(viewport, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
    sendMouse(viewport, QEvent::MouseMove, start + QPoint(50, 0), Qt::NoButton, Qt::LeftButton);
    sendMouse(viewport, QEvent::MouseButtonRelease, start + QPoint(50, 0), Qt::LeftButton, Qt::NoButton);
    QCOMPARE_LE(std::abs(viewport->camera().yawDeg() - (before.yawDeg() - 20.0)), 1e-9); // 0.4 deg/px
    QCOMPARE(viewport->camera().distanceMm(), before.distanceMm());

    QWheelEvent wheel(QPointF(200, 200), QPointF(viewport->mapToGlobal(QPoint(200, 200))), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(viewport, &wheel);
    QCOMPARE_LE(std::abs(viewport->camera().distanceMm() - 0.88 * before.distanceMm()), 1e-9);

    sendMouse(viewport, QEvent::MouseButtonPress, start, Qt::RightButton, Qt::RightButton);
    sendMouse(viewport, QEvent::MouseMove, start + QPoint(10, 10), Qt::NoButton, Qt::RightButton);
    QVERIFY((viewport->camera().targetMm() - before.targetMm()).norm() > 1.0);
}

void TestView3d::doubleClickHomeAndButtonResetTheView()
{
    ArmViewport *viewport = m_view->viewport();
    const OrbitCamera home = viewport->camera();
    const auto moveAway = [&] {
        OrbitCamera moved = home;
        moved.orbit(100.0, 40.0);
        moved.zoom(3.0);
        viewport->setCamera(moved);
        QVERIFY(std::abs(viewport->camera().yawDeg() - home.yawDeg()) > 1.0);
    };
    const auto isHome = [&] {
        return std::abs(viewport->camera().yawDeg() - home.yawDeg()) < 1e-9
            && std::abs(viewport->camera().pitchDeg() - home.pitchDeg()) < 1e-9
            && std::abs(viewport->camera().distanceMm() - home.distanceMm()) < 1e-9;
    };
    moveAway();
    QTest::mouseDClick(viewport, Qt::LeftButton, Qt::NoModifier, QPoint(100, 100));
    QVERIFY(isHome());
    moveAway();
    viewport->setFocus();
    QTest::keyClick(viewport, Qt::Key_Home);
    QVERIFY(isHome());
    moveAway();
    QPushButton *reset = nullptr;
    for (QPushButton *b : m_view->findChildren<QPushButton *>())
        if (b->accessibleName() == QObject::tr("Reset the 3D view"))
            reset = b;
    QVERIFY(reset);
    QTest::mouseClick(reset, Qt::LeftButton);
    QVERIFY(isHome());
}

void TestView3d::scrubberMovesThePose_data()
{
    QTest::addColumn<int>("scrubberSteps");
    QTest::addColumn<double>("timeS");
    QTest::addColumn<QString>("label");
    QTest::newRow("start") << 0 << 0.0 << "0.00 s / 6.00 s";
    QTest::newRow("1.5 s") << 150 << 1.5 << "1.50 s / 6.00 s";
    QTest::newRow("middle") << 300 << 3.0 << "3.00 s / 6.00 s";
    QTest::newRow("end") << 600 << 6.0 << "6.00 s / 6.00 s";
}

void TestView3d::scrubberMovesThePose()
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

void TestView3d::playRunsToTheEndAndStops()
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

void TestView3d::livePosePausesPlayback()
{
    QVERIFY(m_view->setPlan(60.0, [](double tS) { return JointVector::Constant(tS); }).ok());
    m_view->playbackBar()->clock()->play();
    QVERIFY(m_view->playbackBar()->clock()->isPlaying());
    const JointVector live = tableIIIGoal();
    m_view->setPose(live);
    QVERIFY(!m_view->playbackBar()->clock()->isPlaying());
    QCOMPARE_LE((m_view->pose() - live).norm(), 0.0);
}

void TestView3d::invalidPlanIsRefused()
{
    const auto sampler = [](double) { return JointVector::Zero().eval(); };
    const Status zero = m_view->setPlan(0.0, sampler);
    QVERIFY(!zero.ok());
    QCOMPARE(zero.error().code, ErrorCode::InvalidArgument);
    QVERIFY2(QString::fromStdString(zero.error().message).contains("duration is 0"), zero.error().message.c_str());
    QVERIFY(!m_view->setPlan(std::nan(""), sampler).ok());
    QVERIFY(!m_view->setPlan(2.0, ArmView3D::PlanSampler()).ok());
    QVERIFY(!m_view->playbackBar()->isVisible());
    QVERIFY(m_view->viewport()->input().tipPathMm.empty());
}

void TestView3d::everyControlHasAnAccessibleName()
{
    QVERIFY(m_view->setPlan(1.0, [](double) { return JointVector::Zero().eval(); }).ok());
    QVERIFY(!m_view->accessibleName().isEmpty());
    QVERIFY(!m_view->viewport()->accessibleName().isEmpty());
    QCOMPARE(m_view->viewport()->focusPolicy(), Qt::StrongFocus);
    const QList<QWidget *> widgets = m_view->findChildren<QWidget *>();
    int controls = 0;
    for (QWidget *w : widgets) {
        if (qobject_cast<QAbstractButton *>(w) || qobject_cast<QSlider *>(w) || qobject_cast<QLabel *>(w)) {
            QVERIFY2(!w->accessibleName().isEmpty(), qPrintable(w->metaObject()->className()));
            ++controls;
        }
    }
    QCOMPARE(controls, 4); // play, scrubber, time label, reset view
}

SPOONBOT_TEST_MAIN_GUI(TestView3d)
#include "tst_view3d.moc"
