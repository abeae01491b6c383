#pragma once
// What forward kinematics reports about the spoon, all in the base frame (z up, mm, deg).

#include <Eigen/Geometry>

#include <array>

namespace spoonbot {

//! T_base_link[i] for i = 0..5: frame 0 is the base, frame i the end of link i (DH frames).
using LinkFrames = std::array<Eigen::Isometry3d, 6>;

struct SpoonPose
{
    //! Tool frame in the base frame: x = handle (forward), z = bowl up-normal, origin = tip [mm].
    Eigen::Isometry3d T_base_tool = Eigen::Isometry3d::Identity();
    Eigen::Vector3d tipMm = Eigen::Vector3d::Zero(); //!< [mm] spoon tip in the base frame
    Eigen::Vector3d upNormal = Eigen::Vector3d::UnitZ(); //!< unit, bowl "up" in the base frame
    //! [deg] handle angle above the horizontal, measured in the arm's vertical plane from the
    //! horizontal direction pointing away from the base axis at the tip; |pitch| > 90 means
    //! the handle points back toward the axis. Range (-180, 180].
    double pitchDeg = 0.0;
};

} // namespace spoonbot
