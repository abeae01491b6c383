#pragma once
// The MPU6050 on the spoon, synthesized: the accelerometer's specific force (acceleration
// of the tip minus gravity) in the sensor frame, which is the spoon's tool frame. The tip
// acceleration is the second finite difference of forward kinematics at the servo ticks.
// No Qt.

#include "common/types.h"
#include "kinematics/fksolverdh.h"
#include "robot/robotmodel.h"

#include <Eigen/Core>

#include <array>

namespace spoonbot::sim {

class ImuSynth
{
public:
    explicit ImuSynth(const RobotModel &model) : m_fk(model) {}

    //! Adds the actual joint angles [deg] of one tick, `dtS` [s] after the previous one.
    void update(const JointVector &qDeg, double dtS);

    //! Specific force in the sensor frame [mg]; at rest it is 1000 mg against gravity.
    const Eigen::Vector3d &accelMg() const { return m_accelMg; }

private:
    FkSolverDh m_fk;
    std::array<Eigen::Vector3d, 3> m_tipMm{}; //!< [mm] tip at the last three ticks, newest last
    int m_samples = 0;
    Eigen::Vector3d m_accelMg = Eigen::Vector3d::Zero();
};

} // namespace spoonbot::sim
