#pragma once
// The painting area of the 3D view: holds the scene input and the camera, paints a frame on
// demand, and turns mouse and keys into camera moves.

#include "view3d/armscene.h"
#include "view3d/orbitcamera.h"
#include "view3d/scenerenderer.h"

#include <QPoint>
#include <QWidget>

#include <memory>

class QImage;

namespace spoonbot {

class ArmViewport : public QWidget
{
    Q_OBJECT

public:
    explicit ArmViewport(const RobotModel &model, QWidget *parent = nullptr);
    ~ArmViewport() override;

    void setModel(const RobotModel &model);
    //! Everything the next frame shows; repaints.
    void setInput(const SceneInput &input);
    const SceneInput &input() const { return m_input; }
    //! Changes only the solid arm [deg]; repaints.
    void setPose(const JointVector &qDeg);

    const ArmSceneBuilder &sceneBuilder() const { return *m_builder; }
    //! The camera of the last frame (its viewport is this widget's size).
    const OrbitCamera &camera() const { return m_camera; }
    //! Replaces the camera (its viewport follows this widget's size); repaints.
    void setCamera(const OrbitCamera &camera);
    //! The default view: the whole reach seen from the front-left, a little above.
    void resetView();

    //! Paints one frame (background, scene, help text) onto an image of its size.
    void renderTo(QImage &image);

    QSize sizeHint() const override { return QSize(640, 480); }
    QSize minimumSizeHint() const override { return QSize(240, 180); }

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    void paintFrame(QPainter &painter, const QSize &size);

    std::unique_ptr<ArmSceneBuilder> m_builder;
    SceneInput m_input;
    OrbitCamera m_camera;
    SceneRenderer m_renderer;
    QPoint m_lastMousePx;
};

} // namespace spoonbot
