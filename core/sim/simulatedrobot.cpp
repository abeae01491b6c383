#include "sim/simulatedrobot.h"

#include "link/fixedpoint.h"

#include <algorithm>
#include <cmath>

namespace spoonbot::sim {

namespace {

constexpr double kTickS = proto::kServoPeriodMs / 1000.0; //!< [s]

} // namespace

SimulatedRobot::SimulatedRobot(const RobotModel &model, QObject *parent)
    : SimulatedRobot(fixedModel(model), parent)
{
}

SimulatedRobot::SimulatedRobot(ModelSource source, QObject *parent)
    : QObject(parent), m_source(std::move(source)), m_model(m_source()), m_imu(*m_model)
{
    for (int j = 0; j < kJointCount; ++j)
        m_servos[static_cast<std::size_t>(j)] = ServoModel(m_model->homeDeg[j]);
    m_realTimeTimer.setTimerType(Qt::PreciseTimer);
    m_realTimeTimer.setInterval(kRealTimeIntervalMs);
    connect(&m_realTimeTimer, &QTimer::timeout, this, &SimulatedRobot::realTimeTick);
    powerOn();
}

SimulatedRobot::~SimulatedRobot() = default;

void SimulatedRobot::powerOn()
{
    m_wire.clear();
    m_platform.clearTx();
    m_platform.reset();
    m_controller = std::make_unique<fw::Controller>(m_platform);
    m_controller->begin();
}

void SimulatedRobot::receiveFromHost(const QByteArray &bytes)
{
    m_wire.insert(m_wire.end(), bytes.begin(), bytes.end());
    m_peakRxBacklog = std::max(m_peakRxBacklog, m_wire.size());
}

void SimulatedRobot::advanceMs(int ms)
{
    for (int i = 0; i < ms; ++i)
        stepOneMs();
}

void SimulatedRobot::followModel()
{
    ModelSnapshot current = m_source();
    if (current == m_model)
        return;
    m_model = std::move(current);
    m_imu = ImuSynth(*m_model);
}

void SimulatedRobot::stepOneMs()
{
    followModel();
    ++m_nowMs;
    m_platform.setNowMs(m_nowMs);

    m_rxCredit = std::min(m_rxCredit + kUartBytesPerMs, 2.0 * kUartBytesPerMs);
    while (m_rxCredit >= 1.0 && !m_wire.empty()) {
        m_controller->receive(m_wire.front());
        m_wire.pop_front();
        m_rxCredit -= 1.0;
    }
    m_controller->poll();

    for (int j = 0; j < kJointCount; ++j) {
        const std::uint16_t pulse = m_platform.pulseHalfUs(j);
        if (pulse != 0) // an unpowered servo does not move
            m_servos[static_cast<std::size_t>(j)].step(pulseToDeg(j, pulse), 1e-3);
    }
    if (m_nowMs % proto::kServoPeriodMs == 0) {
        m_imu.update(actualDeg(), kTickS);
        std::array<std::int16_t, 3> accel{};
        for (int i = 0; i < 3; ++i)
            accel[static_cast<std::size_t>(i)] =
                static_cast<std::int16_t>(std::clamp(std::lround(m_imu.accelMg()[i]), -32768L, 32767L));
        m_platform.setImu(true, accel); // the simulated arm always has its IMU
        m_controller->servoTick();
        m_controller->poll();
        emit servoTicked();
    }

    m_txCredit = std::min(m_txCredit + kUartBytesPerMs, 2.0 * kUartBytesPerMs);
    const auto whole = static_cast<std::size_t>(m_txCredit);
    const std::deque<std::uint8_t> tx = m_platform.takeTx(whole);
    m_txCredit -= static_cast<double>(tx.size());
    if (tx.empty())
        return;
    QByteArray chunk;
    chunk.reserve(static_cast<qsizetype>(tx.size()));
    for (const std::uint8_t byte : tx)
        chunk.append(static_cast<char>(byte));
    emit bytesToHost(chunk);
}

void SimulatedRobot::startRealTime()
{
    if (m_realTimeTimer.isActive())
        return;
    m_wallClock.start();
    m_wallBaseMs = m_nowMs;
    m_realTimeTimer.start();
}

void SimulatedRobot::stopRealTime()
{
    m_realTimeTimer.stop();
}

void SimulatedRobot::realTimeTick()
{
    const qint64 targetMs = m_wallBaseMs + m_wallClock.elapsed();
    const qint64 behindMs = targetMs - static_cast<qint64>(m_nowMs);
    if (behindMs > kMaxCatchUpMs)
        m_wallBaseMs -= behindMs - kMaxCatchUpMs; // a stalled host: skip, do not burst
    advanceMs(static_cast<int>(std::min<qint64>(behindMs, kMaxCatchUpMs)));
}

JointVector SimulatedRobot::commandedDeg() const
{
    JointVector q;
    for (int j = 0; j < kJointCount; ++j)
        q[j] = fromCdeg(m_controller->commandedCdeg(static_cast<std::uint8_t>(j)));
    return q;
}

JointVector SimulatedRobot::actualDeg() const
{
    JointVector q;
    for (int j = 0; j < kJointCount; ++j)
        q[j] = m_servos[static_cast<std::size_t>(j)].angleDeg();
    return q;
}

double SimulatedRobot::pulseToDeg(int joint, std::uint16_t halfUs) const
{
    const ServoCalibration &servo = m_model->calibration[static_cast<std::size_t>(joint)];
    return (halfUs / 2.0 - servo.zeroPulseUs) / (servo.usPerDeg * servo.direction);
}

} // namespace spoonbot::sim
