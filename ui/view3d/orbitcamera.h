#pragma once
// A perspective camera that orbits a target point: the projection of the 3D view.
// World = robot base frame (z up) [mm]; screen = pixels, origin top-left, y down. No Qt.

#include <Eigen/Core>

namespace spoonbot {

//! A world point seen by the camera.
struct ScreenPoint
{
    double xPx = 0.0;     //!< [px] from the left edge
    double yPx = 0.0;     //!< [px] from the top edge
    double depthMm = 0.0; //!< [mm] along the viewing direction; <= near plane means behind
};

class OrbitCamera
{
public:
    OrbitCamera() { updateBasis(); }

    static constexpr double kNearMm = 10.0;        //!< [mm] nothing closer is drawn
    static constexpr double kMinDistanceMm = 150.0; //!< [mm] zoom-in limit
    static constexpr double kMaxDistanceMm = 6000.0; //!< [mm] zoom-out limit
    static constexpr double kMaxPitchDeg = 89.0;   //!< [deg] stays off the poles (up stays up)

    //! The viewport size [px]; both clamped to >= 1.
    void setViewport(int widthPx, int heightPx);
    int widthPx() const { return m_widthPx; }
    int heightPx() const { return m_heightPx; }

    //! Looks at targetMm from distanceMm, at yawDeg about z (0 = from +x) and pitchDeg above
    //! the horizontal. Distance and pitch are clamped to their limits.
    void setView(const Eigen::Vector3d &targetMm, double distanceMm, double yawDeg, double pitchDeg);
    const Eigen::Vector3d &targetMm() const { return m_targetMm; }
    double distanceMm() const { return m_distanceMm; }
    double yawDeg() const { return m_yawDeg; }
    double pitchDeg() const { return m_pitchDeg; }
    //! [deg] vertical field of view, in (1, 170).
    void setFieldOfViewDeg(double fovDeg);

    //! Turns the camera around the target by a mouse drag [px] (right = turn left, up = look down).
    void orbit(double dxPx, double dyPx);
    //! Moves the target so the point under the mouse at the target's depth follows a drag [px].
    void pan(double dxPx, double dyPx);
    //! Wheel steps (+ = closer); each step changes the distance by kZoomStep.
    void zoom(double steps);

    const Eigen::Vector3d &eyeMm() const { return m_eyeMm; }
    //! World point -> screen; depthMm > kNearMm means in front of the camera.
    ScreenPoint project(const Eigen::Vector3d &worldMm) const;
    //! Screen point and depth -> world point (the inverse of project()).
    Eigen::Vector3d unproject(const ScreenPoint &screen) const;
    //! Pixels per mm at a depth [mm] > 0 (scales thickness and disc sizes with distance).
    double pixelsPerMm(double depthMm) const { return m_focalPx / depthMm; }

    //! Camera basis in world coordinates, unit vectors: right x up = -forward (right-handed).
    const Eigen::Vector3d &right() const { return m_right; }
    const Eigen::Vector3d &up() const { return m_up; }
    const Eigen::Vector3d &forward() const { return m_forward; }

private:
    static constexpr double kOrbitDegPerPx = 0.4; //!< [deg/px]
    static constexpr double kZoomStep = 0.88;     //!< distance factor per wheel step

    //! Recomputes the eye, the basis and the focal length after any change (project() is hot).
    void updateBasis();

    int m_widthPx = 640;
    int m_heightPx = 480;
    Eigen::Vector3d m_targetMm = Eigen::Vector3d::Zero();
    double m_distanceMm = 1000.0; //!< [mm]
    double m_yawDeg = 0.0;        //!< [deg]
    double m_pitchDeg = 20.0;     //!< [deg]
    double m_fovDeg = 40.0;       //!< [deg] vertical
    Eigen::Vector3d m_eyeMm = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_right = Eigen::Vector3d::UnitY();
    Eigen::Vector3d m_up = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d m_forward = -Eigen::Vector3d::UnitX();
    double m_focalPx = 1.0; //!< [px] image distance of the pinhole
};

} // namespace spoonbot
