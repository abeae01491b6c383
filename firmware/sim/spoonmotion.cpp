#include "spoonmotion.h"

#include <sim_avr.h>

#include <cmath>

namespace sim {

namespace {

constexpr double kStepS = 1e-3; //!< [s] the arm's update period
constexpr double kRadToDeg = 180.0 / M_PI;

} // namespace

SpoonMotion::SpoonMotion(avr_t *avr, const spoonbot::RobotModel &model, const PwmRecorder &pwm,
                         const ConfigSniffer &configs, Mpu6050 &imu)
    : m_avr(avr), m_fk(model), m_accel(model), m_pwm(pwm), m_configs(configs), m_imu(imu)
{
    for (int j = 0; j < proto::kJointCount; ++j)
        m_servos[static_cast<std::size_t>(j)] = spoonbot::sim::ServoModel(model.homeDeg[j]);
    m_lastRotation = m_fk.jntToCart(model.homeDeg).rotation();
}

void SpoonMotion::advance()
{
    const std::uint64_t stepCycles = m_avr->frequency / 1000;
    if (m_avr->cycle < m_lastCycle)
        m_lastCycle = m_avr->cycle; // the emulator restarted its count
    while (m_avr->cycle - m_lastCycle >= stepCycles) {
        m_lastCycle += stepCycles;
        step();
    }
}

void SpoonMotion::step()
{
    spoonbot::JointVector qDeg;
    for (int j = 0; j < proto::kJointCount; ++j) {
        auto &servo = m_servos[static_cast<std::size_t>(j)];
        const double pulseUs = m_pwm.pulseUs(j);
        const auto &config = m_configs.config(j);
        if (pulseUs > 0.0 && config) // an unpowered or unconfigured servo does not move
            servo.step((pulseUs - config->zeroPulseUs) / (config->usPerDegX100 / 100.0 * config->direction), kStepS);
        qDeg[j] = servo.angleDeg();
    }
    // The tip's acceleration over one servo period, as the simulated robot takes it: the
    // first-order lag jumps in velocity at every new pulse, and a 1 ms difference would
    // turn each jump into a spike no servo horn under load makes.
    if (++m_msSinceAccel == proto::kServoPeriodMs) {
        m_msSinceAccel = 0;
        m_accel.update(qDeg, proto::kServoPeriodMs / 1000.0);
    }
    const Eigen::Matrix3d rotation = m_fk.jntToCart(qDeg).rotation();
    // Angular rate in the tool frame: the rotation from the last pose, over the step.
    const Eigen::AngleAxisd turn(m_lastRotation.transpose() * rotation);
    const Eigen::Vector3d rateDegS = turn.axis() * (turn.angle() * kRadToDeg / kStepS);
    m_lastRotation = rotation;
    const Eigen::Vector3d accelG = m_accel.accelMg() / 1000.0;
    m_imu.measure({accelG.x(), accelG.y(), accelG.z()}, {rateDegS.x(), rateDegS.y(), rateDegS.z()});
}

} // namespace sim
