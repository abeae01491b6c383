#pragma once
// Paints a Scene with QPainter: perspective projection through an OrbitCamera, the painter's
// algorithm (far shapes first), near-plane clipping, anti-aliased bars and discs.

#include "view3d/armscene.h"
#include "view3d/orbitcamera.h"

#include <QColor>
#include <QCoreApplication>
#include <QImage>
#include <QString>

class QPainter;

namespace spoonbot {

class SceneRenderer
{
    Q_DECLARE_TR_FUNCTIONS(SceneRenderer)

public:
    //! Opacity of the ghost layer: ghosts are drawn opaque into a layer blended once, because
    //! the raster engine strokes translucent thick lines ~20x slower than opaque ones.
    static constexpr double kGhostOpacity = 0.35;

    //! Paints the scene over whatever is already on the painter's device (no background).
    void paint(QPainter &painter, const Scene &scene, const OrbitCamera &camera);

    //! Fill colour of a role; all opaque (ghosts get their transparency from the layer).
    static QColor fillColour(SceneRole role);
    //! The words of a label: "x", "Bowl 2", "Mouth".
    static QString labelText(const SceneLabel &label);

private:
    QImage m_ghostLayer; //!< reused between frames of the same size
};

} // namespace spoonbot
