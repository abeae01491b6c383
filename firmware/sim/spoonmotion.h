#pragma once
// The emulated arm under the emulated MCU: every millisecond the servo pulses (as the
// pins really produce them) become joint angles through the calibration the firmware was
// configured with, the horns follow with the simulated robot's servo lag, and the spoon's
// specific force and angular rate in the sensor frame (the tool frame, as on the real
// spoon) go to the MPU6050.

#include "configsniffer.h"
#include "mpu6050.h"
#include "pwmrecorder.h"

#include "kinematics/fksolverdh.h"
#include "robot/robotmodel.h"
#include "sim/imusynth.h"
#include "sim/servomodel.h"

#include <Eigen/Geometry>

#include <array>

struct avr_t;

namespace sim {

class SpoonMotion
{
public:
    SpoonMotion(avr_t *avr, const spoonbot::RobotModel &model, const PwmRecorder &pwm,
                const ConfigSniffer &configs, Mpu6050 &imu);

    //! Steps the arm through every whole millisecond of emulated time since the last call.
    //! Called from the main loop, not a cycle timer: an MCU reset clears those, and the
    //! arm does not reset with the MCU.
    void advance();

private:
    void step();

    avr_t *m_avr = nullptr;
    spoonbot::FkSolverDh m_fk;
    spoonbot::sim::ImuSynth m_accel;
    const PwmRecorder &m_pwm;
    const ConfigSniffer &m_configs;
    Mpu6050 &m_imu;
    std::array<spoonbot::sim::ServoModel, proto::kJointCount> m_servos;
    Eigen::Matrix3d m_lastRotation = Eigen::Matrix3d::Identity(); //!< R_base_tool a ms ago
    std::uint64_t m_lastCycle = 0; //!< [cycles] emulated time of the last step
    int m_msSinceAccel = 0;        //!< [ms] since the last acceleration update
};

} // namespace sim
