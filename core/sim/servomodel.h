#pragma once
// A hobby servo as the simulated robot sees it: the horn follows the commanded angle with
// a first-order lag, never faster than the servo's no-load speed. No Qt.

namespace spoonbot::sim {

//! First-order lag of a loaded hobby servo [s]: a 10 deg step is 63 % done after ~2.5 servo
//! periods, close to what a 15 kg·cm servo under a spoon arm shows on video.
inline constexpr double kServoTimeConstantS = 0.05;
//! No-load speed of the servo of the paper's Table I: 60 deg in 0.13 s at 7.2 V [deg/s].
inline constexpr double kServoMaxSpeedDegS = 60.0 / 0.13;

class ServoModel
{
public:
    ServoModel() = default;
    explicit ServoModel(double angleDeg) : m_angleDeg(angleDeg) {}

    //! Moves toward `targetDeg` for `dtS` [s]: exact lag step, then the speed limit.
    void step(double targetDeg, double dtS);

    double angleDeg() const { return m_angleDeg; } //!< [deg]

private:
    double m_angleDeg = 0.0; //!< [deg]
};

} // namespace spoonbot::sim
