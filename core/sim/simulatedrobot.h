#pragma once
// The simulated robot: the firmware's own fw::Controller on a host board (SimPlatform),
// five lagging, speed-limited servos (servomodel.h) and a synthesized IMU (imusynth.h),
// behind a 115200-baud virtual UART. Time is emulated in 1 ms steps: by a QTimer against
// the wall clock (startRealTime) or by explicit advanceMs() calls (deterministic tests,
// faster than real time).

#include "common/types.h"
#include "sim/imusynth.h"
#include "sim/servomodel.h"
#include "sim/simplatform.h"
#include "logic/controller.h"
#include "robot/modelsnapshot.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <array>
#include <deque>
#include <memory>

namespace spoonbot::sim {

//! Bytes a 115200-baud 8N1 UART moves per millisecond.
inline constexpr double kUartBytesPerMs = 115200.0 / 10.0 / 1000.0;
//! Longest catch-up of the real-time clock in one timer event [ms] (after a stall).
inline constexpr int kMaxCatchUpMs = 100;
//! Real-time clock timer interval [ms].
inline constexpr int kRealTimeIntervalMs = 5;

class SimulatedRobot : public QObject
{
    Q_OBJECT
public:
    //! Servos start at the model's home pose, unpowered; the board is powered on.
    explicit SimulatedRobot(const RobotModel &model, QObject *parent = nullptr);
    //! Built like the model in force; every millisecond it takes up a new one from `source`
    //! (the arm is what the robot file says it is), the servos staying where they are.
    explicit SimulatedRobot(ModelSource source, QObject *parent = nullptr);
    ~SimulatedRobot() override;

    //! Resets the board (what DTR does when a host opens the port): a fresh controller,
    //! queues emptied, pulses off. The EEPROM and the servos' positions survive.
    void powerOn();
    //! Bytes from the host onto the virtual wire (at 115200 baud into the controller).
    void receiveFromHost(const QByteArray &bytes);

    //! Presses (true) or releases the wired STOP button on the robot.
    void setStopButtonPressed(bool pressed) { m_platform.setStopButton(pressed); }

    //! Runs the board for `ms` emulated milliseconds.
    void advanceMs(int ms);
    void startRealTime();
    void stopRealTime();

    std::uint32_t nowMs() const { return m_nowMs; } //!< [ms] emulated time since construction
    proto::State firmwareState() const { return m_controller->state(); }
    bool servosPowered() const { return m_controller->servosPowered(); }
    //! The controller's commanded angles after its limits [deg] (fixed-point resolution).
    JointVector commandedDeg() const;
    //! Where the servo horns are [deg].
    JointVector actualDeg() const;
    Eigen::Vector3d accelMg() const { return m_imu.accelMg(); } //!< [mg] sensor frame
    const RobotModel &model() const { return *m_model; }
    //! What the firmware was configured with for `joint` (0-based) by CONFIG.
    const proto::JointConfig &firmwareJointConfig(int joint) const
    {
        return m_controller->jointConfig(static_cast<std::uint8_t>(joint));
    }
    //! Largest backlog of host bytes not yet read by the controller [bytes]; the host's
    //! flow control keeps it under the receive capacity.
    std::size_t peakRxBacklogBytes() const { return m_peakRxBacklog; }

signals:
    void bytesToHost(const QByteArray &bytes);
    //! After every servo tick (20 ms of emulated time).
    void servoTicked();

private:
    void stepOneMs();
    void followModel();
    void realTimeTick();
    double pulseToDeg(int joint, std::uint16_t halfUs) const;

    ModelSource m_source;
    ModelSnapshot m_model;
    SimPlatform m_platform;
    std::unique_ptr<fw::Controller> m_controller;
    std::array<ServoModel, kJointCount> m_servos{};
    ImuSynth m_imu;
    std::deque<std::uint8_t> m_wire;   //!< host bytes still on the wire
    double m_rxCredit = 0.0;           //!< [bytes] UART budget carried between steps
    double m_txCredit = 0.0;           //!< [bytes]
    std::size_t m_peakRxBacklog = 0;
    std::uint32_t m_nowMs = 0;         //!< [ms]
    QTimer m_realTimeTimer;
    QElapsedTimer m_wallClock;
    qint64 m_wallBaseMs = 0;           //!< [ms] emulated time when real time started
};

} // namespace spoonbot::sim
