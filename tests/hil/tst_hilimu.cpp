// The MPU6050 on the emulated TWI bus (firmware/sim/mpu6050.h), read by the real firmware
// and reported in STATUS. At rest it measures gravity in the spoon's frame; moving, it
// follows the plan's spoon acceleration within the sensor's noise. Absent, NAKing or
// holding SDA low, the firmware drives the servos on time and reports the IMU missing.

#include "hiltestsupport.h"
#include "common/testmain.h"

#include "common/gravity.h"
#include "kinematics/fksolverdh.h"
#include "robot/robotconfig.h"
#include "sim/servomodel.h"

#include <cmath>
#include <optional>

using namespace spoonbot;
using namespace spoonbot::test;

namespace {

constexpr double kTickS = 0.02;           //!< [s] servo period
//! The sensor's white noise over its 260 Hz DLPF: 400 ug/sqrt(Hz) * sqrt(260 Hz) [mg].
const double kNoiseMg = 0.4 * std::sqrt(260.0);
//! Five sigma of noise plus the firmware's truncation to whole mg [mg].
const double kBoundMg = 5.0 * kNoiseMg + 1.0;
constexpr double kFrameUs = 20000.0;      //!< [us]
constexpr double kEdgeSlackUs = 0.5;      //!< [us] one pulse tick: simavr's edge timing

SetpointCdeg cdegOf(const JointVector &q)
{
    SetpointCdeg s{};
    for (int j = 0; j < kJointCount; ++j)
        s[static_cast<std::size_t>(j)] = static_cast<int16_t>(std::lround(q[j] * 100.0));
    return s;
}

//! Specific force on a spoon moving along q(t) at t, in the tool frame [mg]: the tip's
//! acceleration (central difference, 5 ms) minus gravity, as an accelerometer reads it.
Eigen::Vector3d specificForceMg(const FkSolverDh &fk, const std::function<JointVector(double)> &q, double tS)
{
    constexpr double h = 0.005;
    const Eigen::Isometry3d T = fk.jntToCart(q(tS));
    const Eigen::Vector3d aMmS2 = (fk.jntToCart(q(tS + h)).translation() - 2.0 * T.translation()
                                   + fk.jntToCart(q(tS - h)).translation()) / (h * h);
    const double gMmS2 = kGravityMS2 * 1000.0;
    return T.rotation().transpose() * (aMmS2 + Eigen::Vector3d(0, 0, gMmS2)) * (1000.0 / gMmS2);
}

Eigen::Vector3d accelOf(const proto::Status &s)
{
    return Eigen::Vector3d(s.accelMg[0], s.accelMg[1], s.accelMg[2]);
}

QList<proto::Status> statusesFrom(const HilSession &session, int from)
{
    QList<proto::Status> out;
    for (int i = from; i < session.frameCount(); ++i)
        if (const auto s = unpackFrame<proto::Status>(session.frames()[i]))
            out.append(*s);
    return out;
}

} // namespace

class TestHilImu : public QObject
{
    Q_OBJECT

private slots:
    void cleanup() { m_session.reset(); }

    void atRestItMeasuresGravityInTheSpoonFrame_data();
    void atRestItMeasuresGravityInTheSpoonFrame();
    void movingItFollowsThePlansSpoonAcceleration();
    void aFaultyImuNeverStallsTheServoFrame_data();
    void aFaultyImuNeverStallsTheServoFrame();

private:
    void start(const QStringList &arguments);
    //! Streams `setpoints` from seq 0, START after 8, with heartbeats on.
    void play(const QList<SetpointCdeg> &setpoints);

    std::unique_ptr<HilSession> m_session;
    FkSolverDh m_fk{defaultRobotModel()};
};

void TestHilImu::start(const QStringList &arguments)
{
    m_session = std::make_unique<HilSession>();
    m_session->setHarnessArguments(arguments);
    QString why;
    if (!m_session->start(&why))
        QFAIL(qPrintable(why));
    QVERIFY(m_session->configureAll(roomyConfig()));
    m_session->setHeartbeat(true);
}

void TestHilImu::play(const QList<SetpointCdeg> &setpoints)
{
    QVERIFY(m_session->stream(setpoints, 0, 8));
    // Everything buffered plays out; then the arm settles (servo lag 50 ms).
    QVERIFY(m_session->waitUntilUs(m_session->nowUs() + m_session->hello().bufferSetpoints * kFrameUs + 500000.0));
}

void TestHilImu::atRestItMeasuresGravityInTheSpoonFrame_data()
{
    QTest::addColumn<JointVector>("poseDeg");
    JointVector q;
    q << 0.0, 60.0, -30.0, 0.0, 0.0;
    QTest::newRow("reaching, spoon pitched") << q;
    q << 0.0, 60.0, -30.0, 0.0, -90.0;
    QTest::newRow("spoon on its side") << q;
    q << -30.0, 30.0, 20.0, 45.0, -60.0;
    QTest::newRow("turned, wrist bent") << q;
}

void TestHilImu::atRestItMeasuresGravityInTheSpoonFrame()
{
    QFETCH(JointVector, poseDeg);
    start({QStringLiteral("--imu-seed"), QStringLiteral("7")});
    play(QList<SetpointCdeg>(60, cdegOf(poseDeg)));
    const int from = m_session->frameCount();
    QVERIFY(m_session->waitUntilUs(m_session->nowUs() + 2500000.0));
    const QList<proto::Status> statuses = statusesFrom(*m_session, from);
    QVERIFY2(statuses.size() >= 20, qPrintable(QString::number(statuses.size())));
    const Eigen::Vector3d expected = specificForceMg(m_fk, [&](double) { return poseDeg; }, 0.0);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double squares = 0.0;
    for (const proto::Status &s : statuses) {
        QVERIFY(s.flags & proto::kFlagImuOk);
        const Eigen::Vector3d error = accelOf(s) - expected;
        QVERIFY2(error.cwiseAbs().maxCoeff() <= kBoundMg, qPrintable(QString::number(error.cwiseAbs().maxCoeff())));
        sum += error;
        squares += error.squaredNorm();
    }
    const Eigen::Vector3d mean = sum / statuses.size();
    const double rmsPerAxis = std::sqrt(squares / (3.0 * statuses.size()));
    qInfo("IMU at rest, %lld samples: expected (%.1f, %.1f, %.1f) mg, mean error (%.2f, %.2f, %.2f) mg, "
          "rms %.2f mg per axis (sensor noise %.2f mg)",
          static_cast<long long>(statuses.size()), expected.x(), expected.y(), expected.z(), mean.x(), mean.y(),
          mean.z(), rmsPerAxis, kNoiseMg);
    // The mean finds a wrong frame or scale; the spread finds missing or excess noise.
    QVERIFY(mean.cwiseAbs().maxCoeff() <= 4.0 * kNoiseMg / std::sqrt(double(statuses.size())) + 1.0);
    QVERIFY(rmsPerAxis >= 0.5 * kNoiseMg && rmsPerAxis <= 1.5 * kNoiseMg);
}

void TestHilImu::movingItFollowsThePlansSpoonAcceleration()
{
    start({QStringLiteral("--imu-seed"), QStringLiteral("11")});
    JointVector centre;
    centre << 10.0, 60.0, -30.0, 0.0, 0.0;
    constexpr int kHoldTicks = 50;          // 1 s at the centre first
    constexpr int kMoveTicks = 200;         // then one slow sway, 4 s
    constexpr double kPeriodS = 4.0, kAmplitudeDeg = 20.0;
    const auto plan = [&](double tS) {      // tS from the start of the sway
        JointVector q = centre;
        // Starts at rest: a velocity step would be an acceleration no servo can follow.
        const double s = tS > 0.0 ? 0.5 * (1.0 - std::cos(2.0 * M_PI * tS / kPeriodS)) : 0.0;
        q[1] += kAmplitudeDeg * s;
        q[2] -= kAmplitudeDeg * s;
        q[4] += kAmplitudeDeg * s;
        return q;
    };
    QList<SetpointCdeg> setpoints;
    for (int k = 0; k < kHoldTicks + kMoveTicks; ++k)
        setpoints.append(cdegOf(plan((k - kHoldTicks) * kTickS)));
    const int from = m_session->frameCount();
    play(setpoints);
    // The plan as the servos carry it out: each setpoint is the target from its tick on,
    // the horns follow with the simulated robot's lag (core/sim/servomodel.h), and the
    // accelerometer sees the tip's acceleration over each servo period.
    std::vector<Eigen::Vector3d> expectedMg; // per ms from the first setpoint's tick
    {
        std::array<sim::ServoModel, kJointCount> servos;
        for (int j = 0; j < kJointCount; ++j)
            servos[static_cast<std::size_t>(j)] = sim::ServoModel(centre[j]);
        std::vector<Eigen::Vector3d> tipMm;
        std::vector<Eigen::Matrix3d> rotation;
        for (int ms = 0; ms < (kHoldTicks + kMoveTicks) * 20; ++ms) {
            JointVector q;
            const JointVector target = plan((ms / 20 - kHoldTicks) * kTickS);
            for (int j = 0; j < kJointCount; ++j) {
                servos[static_cast<std::size_t>(j)].step(target[j], 0.001);
                q[j] = servos[static_cast<std::size_t>(j)].angleDeg();
            }
            const Eigen::Isometry3d T = m_fk.jntToCart(q);
            tipMm.push_back(T.translation());
            rotation.push_back(T.rotation());
        }
        const double gMmS2 = kGravityMS2 * 1000.0;
        for (std::size_t ms = 0; ms < tipMm.size(); ++ms) {
            const Eigen::Vector3d a = ms < 40 ? Eigen::Vector3d::Zero().eval()
                                              : Eigen::Vector3d((tipMm[ms] - 2.0 * tipMm[ms - 20] + tipMm[ms - 40]) / (0.02 * 0.02));
            expectedMg.push_back(rotation[ms].transpose() * (a + Eigen::Vector3d(0, 0, gMmS2)) * (1000.0 / gMmS2));
        }
    }
    int checked = 0;
    double worstMg = 0.0, squares = 0.0;
    std::optional<int> underruns;
    for (const proto::Status &s : statusesFrom(*m_session, from)) {
        const int k = s.lastApplied;
        if (k < kHoldTicks + 5 || k >= kHoldTicks + kMoveTicks - 1)
            continue; // not the last setpoint: the arm holds there while time goes on
        // A host too slow to keep the buffer filled (a busy machine) starves the player:
        // the arm halts, and the replica's timeline no longer holds from there.
        if (underruns.value_or(s.underruns) != s.underruns)
            break;
        underruns = s.underruns;
        // Sampled right after setpoint k's tick, on a servo-period grid of unknown phase:
        // the window is the tick before and the one after.
        Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9), high = -low;
        for (int ms = 20 * (k - 1); ms <= 20 * (k + 1); ++ms) {
            low = low.cwiseMin(expectedMg[static_cast<std::size_t>(ms)]);
            high = high.cwiseMax(expectedMg[static_cast<std::size_t>(ms)]);
        }
        const Eigen::Vector3d measured = accelOf(s);
        const Eigen::Vector3d outside = (low - measured).cwiseMax(measured - high).cwiseMax(0.0);
        worstMg = std::max(worstMg, outside.maxCoeff());
        squares += (measured - expectedMg[static_cast<std::size_t>(20 * k)]).squaredNorm();
        ++checked;
    }
    qInfo("IMU moving, %d samples: worst distance outside the executed plan's window %.2f mg (bound %.1f mg), "
          "rms error against its value at the tick %.2f mg per axis",
          checked, worstMg, kBoundMg, std::sqrt(squares / (3.0 * std::max(checked, 1))));
    QVERIFY(checked >= 20);
    QVERIFY(worstMg <= kBoundMg);
}

void TestHilImu::aFaultyImuNeverStallsTheServoFrame_data()
{
    QTest::addColumn<QString>("mode");
    QTest::newRow("absent") << "absent";
    QTest::newRow("NAKing") << "nak";
    QTest::newRow("SDA held low") << "sda-low";
}

void TestHilImu::aFaultyImuNeverStallsTheServoFrame()
{
    QFETCH(QString, mode);
    start({QStringLiteral("--imu"), mode});
    const int from = m_session->frameCount();
    const double since = m_session->nowUs();
    play(ramp(150, 20)); // every frame moves joint 1 by 2 us
    QList<double> frameStartsUs;
    for (const PwmEvent &e : m_session->pwm())
        if (e.joint == 0 && e.tUs > since && e.pulseUs > 0.0)
            frameStartsUs.append(e.tUs);
    QVERIFY2(frameStartsUs.size() >= 140, qPrintable(QString::number(frameStartsUs.size())));
    double worstUs = 0.0;
    for (int i = 1; i < frameStartsUs.size(); ++i)
        worstUs = std::max(worstUs, std::abs(frameStartsUs[i] - frameStartsUs[i - 1] - kFrameUs));
    qInfo("IMU %s: %lld frames, worst servo period error %.2f us", qPrintable(mode),
          static_cast<long long>(frameStartsUs.size()), worstUs);
    QVERIFY(worstUs <= kEdgeSlackUs);
    const QList<proto::Status> statuses = statusesFrom(*m_session, from);
    QVERIFY(statuses.size() >= 20);
    for (const proto::Status &s : statuses) {
        QVERIFY(!(s.flags & proto::kFlagImuOk));
        QCOMPARE(accelOf(s), Eigen::Vector3d::Zero().eval());
    }
}

SPOONBOT_TEST_MAIN_CORE(TestHilImu)
#include "tst_hilimu.moc"
