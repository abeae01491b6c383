#include "view3d/armviewport.h"

#include "view3d/scenerenderer.h"

#include <QImage>
#include <QKeyEvent>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

namespace spoonbot {

namespace {

constexpr double kDefaultYawDeg = -35.0;     //!< [deg] front-left of the arm
constexpr double kDefaultPitchDeg = 22.0;    //!< [deg] a little above
constexpr double kDefaultDistancePerReach = 2.5; //!< camera distance / arm reach
constexpr double kKeyOrbitPx = 15.0;          //!< [px] of drag one arrow key stands for
constexpr double kWheelStepDegrees = 15.0;    //!< [deg] one notch of a mouse wheel (Qt reports 1/8 deg)

} // namespace

ArmViewport::ArmViewport(const RobotModel &model, QWidget *parent)
    : QWidget(parent)
    , m_builder(std::make_unique<ArmSceneBuilder>(model))
{
    setAccessibleName(tr("3D view of the arm"));
    setAccessibleDescription(tr("Drag to turn, right-drag to move, wheel to zoom, double-click or Home to reset. "
                                "Arrow keys turn, + and - zoom."));
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    m_input.poseDeg = model.homeDeg;
    resetView();
}

ArmViewport::~ArmViewport() = default;

void ArmViewport::setModel(const RobotModel &model)
{
    m_builder = std::make_unique<ArmSceneBuilder>(model);
    update();
}

void ArmViewport::setInput(const SceneInput &input)
{
    m_input = input;
    update();
}

void ArmViewport::setPose(const JointVector &qDeg)
{
    m_input.poseDeg = qDeg;
    update();
}

void ArmViewport::setCamera(const OrbitCamera &camera)
{
    m_camera = camera;
    m_camera.setViewport(width(), height());
    update();
}

void ArmViewport::resetView()
{
    m_camera.setView(m_builder->workspaceCentreMm(), kDefaultDistancePerReach * m_builder->reachMm(),
                     kDefaultYawDeg, kDefaultPitchDeg);
    update();
}

void ArmViewport::renderTo(QImage &image)
{
    QPainter painter(&image);
    paintFrame(painter, image.size());
}

void ArmViewport::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    paintFrame(painter, size());
}

void ArmViewport::paintFrame(QPainter &painter, const QSize &size)
{
    m_camera.setViewport(size.width(), size.height());
    QLinearGradient sky(0, 0, 0, size.height());
    sky.setColorAt(0.0, QColor(248, 250, 252));
    sky.setColorAt(1.0, QColor(222, 228, 236));
    painter.fillRect(QRect(QPoint(0, 0), size), sky);

    m_renderer.paint(painter, m_builder->build(m_input), m_camera);

    painter.setPen(palette().color(QPalette::WindowText));
    const QRect textArea = QRect(QPoint(0, 0), size).adjusted(8, 6, -8, -6);
    painter.drawText(textArea, Qt::AlignLeft | Qt::AlignBottom | Qt::TextWordWrap,
                     tr("Grid %1 mm. Drag: turn; right-drag: move; wheel: zoom; double-click: reset.")
                         .arg(ArmSceneBuilder::kGridStepMm, 0, 'f', 0));
}

void ArmViewport::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    m_camera.setViewport(width(), height());
}

void ArmViewport::mousePressEvent(QMouseEvent *event)
{
    m_lastMousePx = event->position().toPoint();
    setFocus(Qt::MouseFocusReason);
}

void ArmViewport::mouseMoveEvent(QMouseEvent *event)
{
    const QPoint now = event->position().toPoint();
    const QPoint delta = now - m_lastMousePx;
    m_lastMousePx = now;
    if (event->buttons() & Qt::LeftButton)
        m_camera.orbit(delta.x(), delta.y());
    else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton))
        m_camera.pan(delta.x(), delta.y());
    else
        return;
    update();
}

void ArmViewport::mouseDoubleClickEvent(QMouseEvent *)
{
    resetView();
}

void ArmViewport::wheelEvent(QWheelEvent *event)
{
    m_camera.zoom(event->angleDelta().y() / 8.0 / kWheelStepDegrees);
    update();
    event->accept();
}

void ArmViewport::keyPressEvent(QKeyEvent *event)
{
    switch (event->key()) {
    case Qt::Key_Left: m_camera.orbit(-kKeyOrbitPx, 0.0); break;
    case Qt::Key_Right: m_camera.orbit(kKeyOrbitPx, 0.0); break;
    case Qt::Key_Up: m_camera.orbit(0.0, -kKeyOrbitPx); break;
    case Qt::Key_Down: m_camera.orbit(0.0, kKeyOrbitPx); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: m_camera.zoom(1.0); break;
    case Qt::Key_Minus: m_camera.zoom(-1.0); break;
    case Qt::Key_Home: resetView(); return;
    default: QWidget::keyPressEvent(event); return;
    }
    update();
}

} // namespace spoonbot
