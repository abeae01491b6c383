#pragma once
// The 3D arm view: the arm drawn from forward kinematics with QPainter (no OpenGL, so it renders
// offscreen), floor grid, bowls, mouth, ghosts of start/goal, the tip path, mouse camera and a
// playback bar that scrubs a plan.

#include "common/error.h"
#include "common/types.h"
#include "robot/robotmodel.h"

#include <Eigen/Core>

#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

class QPushButton;

namespace spoonbot {

class ArmViewport;
class PlaybackBar;

class ArmView3D : public QWidget
{
    Q_OBJECT

public:
    //! Joint angles [deg] of the plan at tS [s] from its start.
    using PlanSampler = std::function<JointVector(double tS)>;

    explicit ArmView3D(const RobotModel &model, QWidget *parent = nullptr);

    //! Replaces the arm (e.g. after the robot configuration changed); keeps the camera.
    void setModel(const RobotModel &model);

    //! The live pose [deg] while the robot moves; pauses playback so the two never fight.
    void setPose(const JointVector &qDeg);
    //! The pose shown now [deg] (live or the playback's).
    JointVector pose() const;

    //! Semi-transparent arms at the start and goal configurations [deg].
    void setGhosts(const JointVector &startDeg, const JointVector &goalDeg);
    void clearGhosts();

    //! Spoon tip positions above bowls 1..N and at the mouth, in the base frame [mm].
    void setMarkers(const std::vector<Eigen::Vector3d> &bowlTipsMm,
                    const std::optional<Eigen::Vector3d> &mouthTipMm);

    //! A tip path to draw, in the base frame [mm]; replaces the plan's path.
    void setPath(const std::vector<Eigen::Vector3d> &tipPathMm);

    //! A plan to play back: duration [s] > 0 and its sampler. Sets the tip path and the
    //! start/goal ghosts from the plan and puts the scrubber at 0 s. InvalidArgument (and
    //! nothing changes) if the duration is not finite and > 0 or the sampler is empty.
    VoidResult setPlan(double durationS, PlanSampler sampler);
    //! Removes the plan, its path, its ghosts and hides the playback controls.
    void clearPlan();

    //! Back to the default camera.
    void resetView();

    //! The painting area (camera, rendering), for tests and benchmarks.
    ArmViewport *viewport() const { return m_viewport; }
    //! The play/pause, scrubber and time label.
    PlaybackBar *playbackBar() const { return m_playback; }

private:
    void showPlanAt(double tS);

    ArmViewport *m_viewport = nullptr;
    PlaybackBar *m_playback = nullptr;
    QPushButton *m_resetButton = nullptr;
    PlanSampler m_sampler;
};

} // namespace spoonbot
