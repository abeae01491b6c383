#include "view3d/orbitcamera.h"

#include "common/types.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace spoonbot {

void OrbitCamera::setViewport(int widthPx, int heightPx)
{
    m_widthPx = std::max(1, widthPx);
    m_heightPx = std::max(1, heightPx);
    updateBasis();
}

void OrbitCamera::setView(const Eigen::Vector3d &targetMm, double distanceMm, double yawDeg, double pitchDeg)
{
    m_targetMm = targetMm;
    m_distanceMm = std::clamp(distanceMm, kMinDistanceMm, kMaxDistanceMm);
    m_yawDeg = std::remainder(yawDeg, 360.0);
    m_pitchDeg = std::clamp(pitchDeg, -kMaxPitchDeg, kMaxPitchDeg);
    updateBasis();
}

void OrbitCamera::setFieldOfViewDeg(double fovDeg)
{
    m_fovDeg = std::clamp(fovDeg, 1.0, 170.0);
    updateBasis();
}

void OrbitCamera::orbit(double dxPx, double dyPx)
{
    setView(m_targetMm, m_distanceMm, m_yawDeg - dxPx * kOrbitDegPerPx, m_pitchDeg + dyPx * kOrbitDegPerPx);
}

void OrbitCamera::pan(double dxPx, double dyPx)
{
    const double mmPerPx = 1.0 / pixelsPerMm(m_distanceMm);
    m_targetMm += (-dxPx * m_right + dyPx * m_up) * mmPerPx;
    updateBasis();
}

void OrbitCamera::zoom(double steps)
{
    setView(m_targetMm, m_distanceMm * std::pow(kZoomStep, steps), m_yawDeg, m_pitchDeg);
}

void OrbitCamera::updateBasis()
{
    const double yaw = degToRad(m_yawDeg);
    const double pitch = degToRad(m_pitchDeg);
    const Eigen::Vector3d fromTarget(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                     std::sin(pitch));
    m_eyeMm = m_targetMm + m_distanceMm * fromTarget;
    m_forward = -fromTarget;
    // Pitch stays below 90 deg, so forward is never parallel to z.
    m_right = m_forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    m_up = m_right.cross(m_forward);
    m_focalPx = 0.5 * m_heightPx / std::tan(0.5 * degToRad(m_fovDeg));
}

ScreenPoint OrbitCamera::project(const Eigen::Vector3d &worldMm) const
{
    const Eigen::Vector3d rel = worldMm - m_eyeMm;
    const double depth = rel.dot(m_forward);
    const double f = m_focalPx / std::max(depth, kNearMm);
    return ScreenPoint{0.5 * m_widthPx + f * rel.dot(m_right), 0.5 * m_heightPx - f * rel.dot(m_up), depth};
}

Eigen::Vector3d OrbitCamera::unproject(const ScreenPoint &screen) const
{
    const double mmPerPx = 1.0 / pixelsPerMm(screen.depthMm);
    const double x = (screen.xPx - 0.5 * m_widthPx) * mmPerPx;
    const double y = (0.5 * m_heightPx - screen.yPx) * mmPerPx;
    return m_eyeMm + x * m_right + y * m_up + screen.depthMm * m_forward;
}

} // namespace spoonbot
