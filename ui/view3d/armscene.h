#pragma once
// What the 3D view shows, as world-space shapes (base frame, z up, mm): the arm from forward
// kinematics (every link frame), ghosts, bowls, mouth, the tip path, the floor grid and axes.
// Widget-free and Qt-free; scenerenderer.h projects and paints it.

#include "common/types.h"
#include "kinematics/fksolverdh.h"
#include "robot/robotmodel.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace spoonbot {

//! What a shape stands for; the renderer picks colour and transparency from it.
enum class SceneRole { Grid, AxisX, AxisY, AxisZ, Base, Link, Joint, SpoonHandle, SpoonBowl,
                       GhostStart, GhostGoal, Bowl, Mouth, Path };

enum class ShapeKind {
    Segment,  //!< two points, drawn as a round-capped bar of diameter 2 * radiusMm
    Disc,     //!< one point, a screen-facing disc of radius radiusMm
    Polygon,  //!< closed outline through the points, filled
    Polyline, //!< open line through the points, width 2 * radiusMm
};

struct SceneShape
{
    ShapeKind kind = ShapeKind::Segment;
    SceneRole role = SceneRole::Link;
    std::vector<Eigen::Vector3d> pointsMm; //!< [mm] base frame
    double radiusMm = 1.0;                 //!< [mm] half thickness or disc radius
};

//! A text anchored in the world; the renderer words it (axis name, "Bowl N", "Mouth").
struct SceneLabel
{
    SceneRole role = SceneRole::AxisX; //!< AxisX/Y/Z, Bowl (with bowlNumber) or Mouth
    int bowlNumber = 0;                //!< 1-based, for SceneRole::Bowl
    Eigen::Vector3d anchorMm = Eigen::Vector3d::Zero(); //!< [mm]
};

struct Scene
{
    std::vector<SceneShape> floor;  //!< grid, axes, plumb lines: under everything, drawn first
    std::vector<SceneShape> ghosts; //!< start/goal arms: drawn far to near in one translucent layer
    std::vector<SceneShape> shapes; //!< everything else: drawn far to near, over the ghosts
    std::vector<SceneLabel> labels; //!< drawn last, on top
};

//! The inputs of one frame.
struct SceneInput
{
    JointVector poseDeg = JointVector::Zero();          //!< [deg] the solid arm
    std::optional<JointVector> ghostStartDeg;           //!< [deg]
    std::optional<JointVector> ghostGoalDeg;            //!< [deg]
    std::vector<Eigen::Vector3d> bowlTipsMm;            //!< [mm] spoon tip above bowls 1..N
    std::optional<Eigen::Vector3d> mouthTipMm;          //!< [mm]
    std::vector<Eigen::Vector3d> tipPathMm;             //!< [mm]
};

class ArmSceneBuilder
{
public:
    static constexpr double kGridStepMm = 50.0;  //!< [mm] spacing of the floor lines
    static constexpr double kBowlRadiusMm = 45.0; //!< [mm] drawn rim of a bowl

    explicit ArmSceneBuilder(const RobotModel &model);

    Scene build(const SceneInput &input) const;

    //! Spoon tip in the base frame [mm] at joint angles [deg].
    Eigen::Vector3d tipMm(const JointVector &qDeg) const;
    //! Joint origins 1..5 and the tip (6 points) in the base frame [mm].
    std::vector<Eigen::Vector3d> jointOriginsMm(const JointVector &qDeg) const;

    //! [mm] height of the floor grid: the lowest point the arm can reach, so nothing is under it.
    double floorZMm() const { return m_floorZMm; }
    //! [mm] half the side of the square floor grid (the reach, rounded up to grid lines).
    double gridHalfSizeMm() const { return m_gridHalfSizeMm; }
    //! [mm] centre of the reachable volume: where the default camera looks.
    Eigen::Vector3d workspaceCentreMm() const;
    //! [mm] the arm's reach from the shoulder (sum of the link lengths).
    double reachMm() const { return m_reachMm; }

private:
    void addArm(const JointVector &qDeg, bool ghost, SceneRole ghostRole, std::vector<SceneShape> &out) const;
    void addSpoonBowl(const SpoonPose &spoon, SceneRole role, std::vector<SceneShape> &out) const;
    void addFloor(Scene &scene) const;
    void addMarkers(const SceneInput &input, Scene &scene) const;
    void addDropLine(const Eigen::Vector3d &pointMm, Scene &scene) const;
    void addPath(const std::vector<Eigen::Vector3d> &tipPathMm, std::vector<SceneShape> &out) const;

    FkSolverDh m_fk;
    double m_shoulderZMm = 0.0;   //!< [mm]
    double m_reachMm = 0.0;       //!< [mm]
    double m_floorZMm = 0.0;      //!< [mm]
    double m_gridHalfSizeMm = 0.0; //!< [mm]
};

} // namespace spoonbot
