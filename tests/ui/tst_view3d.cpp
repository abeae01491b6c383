// The 3D view as a widget, offscreen: it renders the arm where the camera says, poses and
// ghosts change the pixels, the mouse and keys move the camera, and every control has an
// accessible name. Playback: tst_view3d_playback.cpp.

#include "common/paperposes.h"
#include "common/testmain.h"

#include "robot/robotconfig.h"
#include "view3d/armscene.h"
#include "view3d/armview3d.h"
#include "view3d/armviewport.h"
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
using spoonbot::test::tableIIIGoal;
using spoonbot::test::tableIIIStart;

namespace {

constexpr int kViewWidthPx = 640;
constexpr int kViewHeightPx = 480;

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
