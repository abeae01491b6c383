#include "view3d/armscene.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace spoonbot {

namespace {

constexpr double kLinkRadiusMm = 9.0;          //!< [mm] arm links 1..4
constexpr double kJointRadiusMm = 14.0;        //!< [mm] joint housings
constexpr double kHandleRadiusMm = 3.5;        //!< [mm] spoon handle (link 5)
constexpr double kSpoonHalfLengthMm = 20.0;    //!< [mm] bowl of the spoon, along the handle
constexpr double kSpoonHalfWidthMm = 13.0;     //!< [mm] bowl of the spoon, across
constexpr double kBaseRadiusMm = 45.0;         //!< [mm] base plate
constexpr double kAxisLengthMm = 100.0;        //!< [mm] drawn x/y/z axes
constexpr double kMarkerDotRadiusMm = 5.0;     //!< [mm] taught bowl tip position
constexpr double kMouthRadiusMm = 14.0;        //!< [mm]
constexpr int kOutlinePoints = 24;             //!< polygon points of a circle or ellipse
constexpr std::size_t kPathChunkPoints = 9;    //!< path points per depth-sorted piece

//! Closed outline of an ellipse with semi-axes along unit vectors u, v [mm].
std::vector<Eigen::Vector3d> ellipse(const Eigen::Vector3d &centreMm, const Eigen::Vector3d &u, double ru,
                                     const Eigen::Vector3d &v, double rv)
{
    std::vector<Eigen::Vector3d> points;
    points.reserve(kOutlinePoints);
    for (int i = 0; i < kOutlinePoints; ++i) {
        const double phi = 2.0 * kPi * i / kOutlinePoints;
        points.push_back(centreMm + ru * std::cos(phi) * u + rv * std::sin(phi) * v);
    }
    return points;
}

SceneShape segment(SceneRole role, const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radiusMm)
{
    return SceneShape{ShapeKind::Segment, role, {a, b}, radiusMm};
}

SceneShape disc(SceneRole role, const Eigen::Vector3d &centre, double radiusMm)
{
    return SceneShape{ShapeKind::Disc, role, {centre}, radiusMm};
}

} // namespace

ArmSceneBuilder::ArmSceneBuilder(const RobotModel &model)
    : m_fk(model)
{
    LinkFrames frames;
    m_fk.jntToFrames(JointVector::Zero(), frames);
    m_shoulderZMm = frames[1].translation().z();
    for (std::size_t i = 1; i < kJointCount; ++i)
        m_reachMm += std::hypot(model.dh[i].aMm, model.dh[i].dMm);
    m_reachMm += model.tool.tipMm.norm();
    m_floorZMm = m_shoulderZMm - m_reachMm;
    m_gridHalfSizeMm = std::ceil(m_reachMm / kGridStepMm) * kGridStepMm;
}

Eigen::Vector3d ArmSceneBuilder::tipMm(const JointVector &qDeg) const
{
    return m_fk.jntToCart(qDeg).translation();
}

std::vector<Eigen::Vector3d> ArmSceneBuilder::jointOriginsMm(const JointVector &qDeg) const
{
    LinkFrames frames;
    m_fk.jntToFrames(qDeg, frames);
    std::vector<Eigen::Vector3d> points;
    for (std::size_t i = 0; i < kJointCount; ++i)
        points.push_back(frames[i].translation());
    points.push_back(m_fk.spoonFromFrames(frames).tipMm);
    return points;
}

Eigen::Vector3d ArmSceneBuilder::workspaceCentreMm() const
{
    return Eigen::Vector3d(0.0, 0.0, 0.5 * (m_shoulderZMm + m_floorZMm));
}

Scene ArmSceneBuilder::build(const SceneInput &input) const
{
    Scene scene;
    addFloor(scene);
    scene.shapes.push_back(SceneShape{ShapeKind::Polygon, SceneRole::Base,
                                      ellipse(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), kBaseRadiusMm,
                                              Eigen::Vector3d::UnitY(), kBaseRadiusMm),
                                      1.0});
    if (input.ghostStartDeg)
        addArm(*input.ghostStartDeg, true, SceneRole::GhostStart, scene.ghosts);
    if (input.ghostGoalDeg)
        addArm(*input.ghostGoalDeg, true, SceneRole::GhostGoal, scene.ghosts);
    addArm(input.poseDeg, false, SceneRole::Link, scene.shapes);
    addDropLine(tipMm(input.poseDeg), scene);
    addMarkers(input, scene);
    addPath(input.tipPathMm, scene.shapes);
    return scene;
}

void ArmSceneBuilder::addArm(const JointVector &qDeg, bool ghost, SceneRole ghostRole,
                             std::vector<SceneShape> &out) const
{
    LinkFrames frames;
    m_fk.jntToFrames(qDeg, frames);
    const SpoonPose spoon = m_fk.spoonFromFrames(frames);
    const auto role = [&](SceneRole solid) { return ghost ? ghostRole : solid; };

    // Links 1..4 are the arm; link 5 ends at the spoon, so it is drawn as the handle.
    for (std::size_t i = 0; i + 1 < kJointCount; ++i)
        out.push_back(segment(role(SceneRole::Link), frames[i].translation(), frames[i + 1].translation(),
                              kLinkRadiusMm));
    const Eigen::Vector3d forward = spoon.T_base_tool.linear().col(0);
    const Eigen::Vector3d bowlCentre = spoon.tipMm - kSpoonHalfLengthMm * forward;
    out.push_back(segment(role(SceneRole::SpoonHandle), frames[kJointCount - 1].translation(), bowlCentre,
                          kHandleRadiusMm));
    for (std::size_t i = 0; i < kJointCount; ++i)
        out.push_back(disc(role(SceneRole::Joint), frames[i].translation(), kJointRadiusMm));
    addSpoonBowl(spoon, role(SceneRole::SpoonBowl), out);
}

void ArmSceneBuilder::addSpoonBowl(const SpoonPose &spoon, SceneRole role, std::vector<SceneShape> &out) const
{
    // The bowl lies in the plane whose normal is the bowl's up-normal; its front end is the tip.
    const Eigen::Vector3d forward = spoon.T_base_tool.linear().col(0);
    const Eigen::Vector3d across = spoon.T_base_tool.linear().col(1);
    const Eigen::Vector3d centre = spoon.tipMm - kSpoonHalfLengthMm * forward;
    out.push_back(SceneShape{ShapeKind::Polygon, role,
                             ellipse(centre, forward, kSpoonHalfLengthMm, across, kSpoonHalfWidthMm), 1.0});
}

void ArmSceneBuilder::addFloor(Scene &scene) const
{
    const double h = m_gridHalfSizeMm;
    const double z = m_floorZMm;
    const int lines = static_cast<int>(std::lround(2.0 * h / kGridStepMm));
    for (int i = 0; i <= lines; ++i) {
        const double c = -h + i * kGridStepMm;
        scene.floor.push_back(segment(SceneRole::Grid, {c, -h, z}, {c, h, z}, 0.5));
        scene.floor.push_back(segment(SceneRole::Grid, {-h, c, z}, {h, c, z}, 0.5));
    }
    const Eigen::Vector3d origin(0.0, 0.0, z);
    const std::pair<SceneRole, Eigen::Vector3d> axes[] = {{SceneRole::AxisX, Eigen::Vector3d::UnitX()},
                                                          {SceneRole::AxisY, Eigen::Vector3d::UnitY()},
                                                          {SceneRole::AxisZ, Eigen::Vector3d::UnitZ()}};
    for (const auto &[role, direction] : axes) {
        scene.floor.push_back(segment(role, origin, origin + kAxisLengthMm * direction, 2.0));
        scene.labels.push_back(SceneLabel{role, 0, origin + 1.15 * kAxisLengthMm * direction});
    }
}

void ArmSceneBuilder::addMarkers(const SceneInput &input, Scene &scene) const
{
    for (std::size_t i = 0; i < input.bowlTipsMm.size(); ++i) {
        const Eigen::Vector3d &tip = input.bowlTipsMm[i];
        scene.shapes.push_back(SceneShape{ShapeKind::Polygon, SceneRole::Bowl,
                                          ellipse(tip, Eigen::Vector3d::UnitX(), kBowlRadiusMm,
                                                  Eigen::Vector3d::UnitY(), kBowlRadiusMm),
                                          1.0});
        scene.shapes.push_back(disc(SceneRole::Bowl, tip, kMarkerDotRadiusMm));
        addDropLine(tip, scene);
        const int number = static_cast<int>(i) + 1;
        scene.labels.push_back(SceneLabel{SceneRole::Bowl, number, tip + Eigen::Vector3d(0, 0, 25.0)});
    }
    if (input.mouthTipMm) {
        scene.shapes.push_back(disc(SceneRole::Mouth, *input.mouthTipMm, kMouthRadiusMm));
        addDropLine(*input.mouthTipMm, scene);
        scene.labels.push_back(SceneLabel{SceneRole::Mouth, 0, *input.mouthTipMm + Eigen::Vector3d(0, 0, 30.0)});
    }
}

void ArmSceneBuilder::addDropLine(const Eigen::Vector3d &pointMm, Scene &scene) const
{
    // A plumb line to the floor and its foot show where a floating point really is.
    const Eigen::Vector3d footMm(pointMm.x(), pointMm.y(), m_floorZMm);
    scene.floor.push_back(segment(SceneRole::Grid, pointMm, footMm, 0.8));
    scene.floor.push_back(disc(SceneRole::Grid, footMm, kMarkerDotRadiusMm));
}

void ArmSceneBuilder::addPath(const std::vector<Eigen::Vector3d> &tipPathMm, std::vector<SceneShape> &out) const
{
    // Short overlapping pieces, so the depth sort can put parts of the path in front of the arm.
    for (std::size_t first = 0; first + 1 < tipPathMm.size(); first += kPathChunkPoints - 1) {
        const std::size_t last = std::min(first + kPathChunkPoints, tipPathMm.size());
        out.push_back(SceneShape{ShapeKind::Polyline, SceneRole::Path,
                                 {tipPathMm.begin() + static_cast<std::ptrdiff_t>(first),
                                  tipPathMm.begin() + static_cast<std::ptrdiff_t>(last)},
                                 1.5});
    }
}

} // namespace spoonbot
