#pragma once
// Paints a Scene with QPainter: perspective projection through an OrbitCamera, the painter's
// algorithm (far shapes first), near-plane clipping, anti-aliased bars and discs.

#include "view3d/armscene.h"
#include "view3d/orbitcamera.h"

#include <QColor>
#include <QCoreApplication>
#include <QString>

class QPainter;

namespace spoonbot {

class SceneRenderer
{
    Q_DECLARE_TR_FUNCTIONS(SceneRenderer)

public:
    //! Paints the scene over whatever is already on the painter's device (no background).
    static void paint(QPainter &painter, const Scene &scene, const OrbitCamera &camera);

    //! Fill colour of a role (ghosts and bowls translucent).
    static QColor fillColour(SceneRole role);
    //! The words of a label: "x", "Bowl 2", "Mouth".
    static QString labelText(const SceneLabel &label);
};

} // namespace spoonbot
