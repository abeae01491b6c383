#include "view3d/scenerenderer.h"

#include <QPainter>
#include <QPolygonF>

#include <algorithm>

namespace spoonbot {

namespace {

constexpr double kMinLineWidthPx = 1.0; //!< [px] thinnest line, however far away
constexpr int kLabelPaddingPx = 3;       //!< [px] around label text

QPointF toPoint(const ScreenPoint &s)
{
    return QPointF(s.xPx, s.yPx);
}

QColor outlineColour(SceneRole role)
{
    QColor c = SceneRenderer::fillColour(role).darker(170);
    c.setAlpha(std::min(255, SceneRenderer::fillColour(role).alpha() + 60));
    return c;
}

//! Clips the segment a-b to the half space in front of the near plane; false if all behind.
bool clipToNear(const OrbitCamera &camera, Eigen::Vector3d &a, Eigen::Vector3d &b)
{
    const double near = OrbitCamera::kNearMm;
    const double da = (a - camera.eyeMm()).dot(camera.forward());
    const double db = (b - camera.eyeMm()).dot(camera.forward());
    if (da <= near && db <= near)
        return false;
    if (da < near)
        a = a + (b - a) * ((near - da) / (db - da));
    else if (db < near)
        b = b + (a - b) * ((near - db) / (da - db));
    return true;
}

void paintSegment(QPainter &painter, const OrbitCamera &camera, const SceneShape &shape)
{
    Eigen::Vector3d a = shape.pointsMm[0];
    Eigen::Vector3d b = shape.pointsMm[1];
    if (!clipToNear(camera, a, b))
        return;
    const ScreenPoint sa = camera.project(a);
    const ScreenPoint sb = camera.project(b);
    const double widthPx = std::max(kMinLineWidthPx, 2.0 * shape.radiusMm * camera.pixelsPerMm(0.5 * (sa.depthMm + sb.depthMm)));
    const bool solid = shape.role == SceneRole::Link || shape.role == SceneRole::SpoonHandle;
    if (solid) {
        // A dark edge under a lighter core reads as a cylinder outline.
        painter.setPen(QPen(outlineColour(shape.role), widthPx, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(toPoint(sa), toPoint(sb));
        painter.setPen(QPen(SceneRenderer::fillColour(shape.role), std::max(kMinLineWidthPx, widthPx - 3.0),
                            Qt::SolidLine, Qt::RoundCap));
    } else {
        painter.setPen(QPen(SceneRenderer::fillColour(shape.role), widthPx, Qt::SolidLine, Qt::RoundCap));
    }
    painter.drawLine(toPoint(sa), toPoint(sb));
}

void paintDisc(QPainter &painter, const OrbitCamera &camera, const SceneShape &shape)
{
    const ScreenPoint c = camera.project(shape.pointsMm[0]);
    const double rPx = shape.radiusMm * camera.pixelsPerMm(c.depthMm);
    painter.setPen(QPen(outlineColour(shape.role), 1.5));
    painter.setBrush(SceneRenderer::fillColour(shape.role));
    painter.drawEllipse(toPoint(c), rPx, rPx);
}

QPolygonF projected(const OrbitCamera &camera, const SceneShape &shape)
{
    QPolygonF polygon;
    polygon.reserve(static_cast<int>(shape.pointsMm.size()));
    for (const Eigen::Vector3d &p : shape.pointsMm)
        polygon.append(toPoint(camera.project(p)));
    return polygon;
}

void paintShape(QPainter &painter, const OrbitCamera &camera, const SceneShape &shape)
{
    switch (shape.kind) {
    case ShapeKind::Segment:
        paintSegment(painter, camera, shape);
        break;
    case ShapeKind::Disc:
        paintDisc(painter, camera, shape);
        break;
    case ShapeKind::Polygon:
        painter.setPen(QPen(outlineColour(shape.role), 1.5));
        painter.setBrush(SceneRenderer::fillColour(shape.role));
        painter.drawPolygon(projected(camera, shape));
        break;
    case ShapeKind::Polyline: {
        const double depth = camera.project(shape.pointsMm.front()).depthMm;
        const double widthPx = std::max(kMinLineWidthPx, 2.0 * shape.radiusMm * camera.pixelsPerMm(depth));
        painter.setPen(QPen(SceneRenderer::fillColour(shape.role), widthPx, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.setBrush(Qt::NoBrush);
        painter.drawPolyline(projected(camera, shape));
        break;
    }
    }
}

//! Mean depth [mm]; discs are pulled forward by their radius so joints sit on their links.
double sortDepth(const OrbitCamera &camera, const SceneShape &shape)
{
    double sum = 0.0;
    for (const Eigen::Vector3d &p : shape.pointsMm)
        sum += (p - camera.eyeMm()).dot(camera.forward());
    const double mean = sum / static_cast<double>(shape.pointsMm.size());
    return shape.kind == ShapeKind::Disc ? mean - shape.radiusMm : mean;
}

//! Shapes other than bars are drawn only when wholly in front of the near plane.
bool inFront(const OrbitCamera &camera, const SceneShape &shape)
{
    if (shape.kind == ShapeKind::Segment)
        return true; // clipped while painting
    return std::all_of(shape.pointsMm.begin(), shape.pointsMm.end(), [&](const Eigen::Vector3d &p) {
        return (p - camera.eyeMm()).dot(camera.forward()) > OrbitCamera::kNearMm;
    });
}

void paintSorted(QPainter &painter, const OrbitCamera &camera, const std::vector<SceneShape> &shapes)
{
    std::vector<std::pair<double, const SceneShape *>> order;
    order.reserve(shapes.size());
    for (const SceneShape &shape : shapes) {
        if (inFront(camera, shape))
            order.emplace_back(sortDepth(camera, shape), &shape);
    }
    std::stable_sort(order.begin(), order.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
    for (const auto &entry : order)
        paintShape(painter, camera, *entry.second);
}

void paintLabel(QPainter &painter, const OrbitCamera &camera, const SceneLabel &label)
{
    const ScreenPoint s = camera.project(label.anchorMm);
    if (s.depthMm <= OrbitCamera::kNearMm)
        return;
    const QString text = SceneRenderer::labelText(label);
    QRectF box = painter.fontMetrics().boundingRect(text);
    box.adjust(-kLabelPaddingPx, -kLabelPaddingPx, kLabelPaddingPx, kLabelPaddingPx);
    box.moveCenter(toPoint(s));
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 200));
    painter.drawRoundedRect(box, 3, 3);
    QColor ink = SceneRenderer::fillColour(label.role).darker(200);
    ink.setAlpha(255);
    painter.setPen(ink);
    painter.drawText(box, Qt::AlignCenter, text);
}

} // namespace

QColor SceneRenderer::fillColour(SceneRole role)
{
    switch (role) {
    case SceneRole::Grid: return QColor(175, 183, 194);
    case SceneRole::AxisX: return QColor(205, 45, 45);
    case SceneRole::AxisY: return QColor(40, 150, 60);
    case SceneRole::AxisZ: return QColor(45, 85, 210);
    case SceneRole::Base: return QColor(95, 98, 110);
    case SceneRole::Link: return QColor(80, 125, 180);
    case SceneRole::Joint: return QColor(245, 185, 60);
    case SceneRole::SpoonHandle: return QColor(165, 170, 182);
    case SceneRole::SpoonBowl: return QColor(195, 205, 222);
    case SceneRole::GhostStart: return QColor(40, 170, 90);
    case SceneRole::GhostGoal: return QColor(190, 70, 200);
    case SceneRole::Bowl: return QColor(245, 200, 155);
    case SceneRole::Mouth: return QColor(220, 55, 85);
    case SceneRole::Path: return QColor(200, 30, 120);
    }
    return QColor(Qt::black);
}

QString SceneRenderer::labelText(const SceneLabel &label)
{
    switch (label.role) {
    case SceneRole::AxisX: return tr("x");
    case SceneRole::AxisY: return tr("y");
    case SceneRole::AxisZ: return tr("z");
    case SceneRole::Bowl: return tr("Bowl %1").arg(label.bowlNumber);
    case SceneRole::Mouth: return tr("Mouth");
    default: return QString();
    }
}

void SceneRenderer::paint(QPainter &painter, const Scene &scene, const OrbitCamera &camera)
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    for (const SceneShape &shape : scene.floor)
        paintShape(painter, camera, shape);

    if (!scene.ghosts.empty()) {
        const qreal dpr = painter.device()->devicePixelRatioF();
        const QSize sizePx(qRound(painter.device()->width() * dpr), qRound(painter.device()->height() * dpr));
        if (m_ghostLayer.size() != sizePx)
            m_ghostLayer = QImage(sizePx, QImage::Format_ARGB32_Premultiplied);
        m_ghostLayer.setDevicePixelRatio(dpr);
        m_ghostLayer.fill(Qt::transparent);
        QPainter layer(&m_ghostLayer);
        layer.setRenderHint(QPainter::Antialiasing, true);
        paintSorted(layer, camera, scene.ghosts);
        layer.end();
        painter.setOpacity(kGhostOpacity);
        painter.drawImage(QPointF(0, 0), m_ghostLayer);
        painter.setOpacity(1.0);
    }
    paintSorted(painter, camera, scene.shapes);

    for (const SceneLabel &label : scene.labels)
        paintLabel(painter, camera, label);
    painter.restore();
}

} // namespace spoonbot
