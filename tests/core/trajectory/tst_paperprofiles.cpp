// The paper's numbers (Tables IV, VI, VII) and the closed forms behind them: joint 5 moves
// -101 -> 0.5 deg (Delta = 101.5 deg) in T = 6 s, rest to rest.

#include "common/testmain.h"
#include "trajectory/metrics.h"
#include "trajectory/planner.h"
#include "trajectory/polynomialbasis.h"
#include "trajectorytestsupport.h"

#include <QtTest/QTest>

#include <cmath>

using namespace spoonbot;
using namespace spoonbot::test;

namespace {

Trajectory paperTrajectory(const char *name)
{
    const Result<Trajectory> tr = planTrajectory(paperInput(*parseProfile(name)));
    if (!tr.ok())
        qFatal("%s", tr.error().message.c_str());
    return *tr;
}

constexpr double D = kPaperDeltaDeg;
constexpr double T = kPaperDurationS;

} // namespace

class TestPaperProfiles : public QObject
{
    Q_OBJECT

private slots:
    // Table VII: velocity and acceleration of joint 5 at 0, 3 and 6 s, against closed forms
    // (parabolic v = 2 D t / T^2, cubic v = 6 D (t/T^2 - t^2/T^3), septic/nonic peak factors).
    void tableSevenRates_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<double>("tS");
        QTest::addColumn<double>("velocity");
        QTest::addColumn<double>("accel");
        QTest::newRow("parabolic 0 s") << "parabolic" << 0.0 << 0.0 << 2 * D / (T * T);
        QTest::newRow("parabolic 3 s") << "parabolic" << 3.0 << D / T << 2 * D / (T * T);
        QTest::newRow("parabolic 6 s") << "parabolic" << 6.0 << 2 * D / T << 2 * D / (T * T);
        QTest::newRow("cubic 0 s") << "cubic" << 0.0 << 0.0 << 6 * D / (T * T);
        QTest::newRow("cubic 3 s") << "cubic" << 3.0 << 1.5 * D / T << 0.0;
        QTest::newRow("cubic 6 s") << "cubic" << 6.0 << 0.0 << -6 * D / (T * T);
        QTest::newRow("septic 0 s") << "septic" << 0.0 << 0.0 << 0.0;
        QTest::newRow("septic 3 s") << "septic" << 3.0 << 2.1875 * D / T << 0.0;
        QTest::newRow("septic 6 s") << "septic" << 6.0 << 0.0 << 0.0;
        QTest::newRow("nonic 0 s") << "nonic" << 0.0 << 0.0 << 0.0;
        QTest::newRow("nonic 3 s") << "nonic" << 3.0 << 2.4609375 * D / T << 0.0;
        QTest::newRow("nonic 6 s") << "nonic" << 6.0 << 0.0 << 0.0;
    }
    void tableSevenRates()
    {
        QFETCH(QString, profile);
        QFETCH(double, tS);
        QFETCH(double, velocity);
        QFETCH(double, accel);
        const JointState s = paperTrajectory(profile.toLatin1().constData()).at(tS);
        QVERIFY2(std::abs(s.v[kPaperJoint] - velocity) < 1e-9, qPrintable(QString::number(s.v[kPaperJoint], 'g', 12)));
        QVERIFY2(std::abs(s.a[kPaperJoint] - accel) < 1e-9, qPrintable(QString::number(s.a[kPaperJoint], 'g', 12)));
    }

    // The headline numbers of Table VII to their printed digits.
    void tableSevenHeadlines_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<int>("quantity"); // 1 velocity peak, 2 acceleration peak
        QTest::addColumn<double>("expected");
        QTest::addColumn<double>("tolerance");
        QTest::addColumn<double>("atS");
        QTest::newRow("septic peak velocity 37.005") << "septic" << 1 << 37.005 << 5e-4 << 3.0;
        QTest::newRow("nonic peak velocity 41.6") << "nonic" << 1 << 41.63 << 5e-3 << 3.0;
        QTest::newRow("cubic peak velocity 25.375") << "cubic" << 1 << 25.375 << 1e-9 << 3.0;
        QTest::newRow("cubic peak acceleration 16.92") << "cubic" << 2 << 16.92 << 5e-3 << 0.0;
        QTest::newRow("parabolic peak velocity 33.83 at T") << "parabolic" << 1 << 33.83 << 5e-3 << 6.0;
    }
    void tableSevenHeadlines()
    {
        QFETCH(QString, profile);
        QFETCH(int, quantity);
        QFETCH(double, expected);
        QFETCH(double, tolerance);
        QFETCH(double, atS);
        const TrajectoryMetrics m = computeMetrics(paperTrajectory(profile.toLatin1().constData()));
        const Peak &peak = quantity == 1 ? m.joints[kPaperJoint].velocity : m.joints[kPaperJoint].acceleration;
        QVERIFY2(std::abs(peak.value - expected) < tolerance, qPrintable(QString::number(peak.value, 'g', 12)));
        // Cubic acceleration peaks at both ends with the same size; either end is right.
        const bool atEitherEnd = atS == 0.0 && std::abs(peak.tS - T) < 1e-6;
        QVERIFY2(std::abs(peak.tS - atS) < 1e-6 || atEitherEnd, qPrintable(QString::number(peak.tS, 'g', 12)));
    }

    void parabolicAccelerationIsConstant()
    {
        const Trajectory tr = paperTrajectory("parabolic");
        for (double t = 0.0; t <= T; t += 0.25)
            QVERIFY(std::abs(tr.at(t).a[kPaperJoint] - 5.638888888888889) < 1e-9);
        QCOMPARE(tr.at(T).q[kPaperJoint], 0.5);
    }

    // Tables IV and VI, joint-5 columns, as coefficients in t: exactly the closed forms
    // (eq. 31: 35 D / T^4 ...; eq. 50 with the alternating signs restored), and the paper's
    // printed values within their rounding (the paper prints e = 2.72 for 35 D / T^4 = 2.741).
    void jointFiveCoefficients_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<int>("power");
        QTest::addColumn<double>("closedForm");
        QTest::addColumn<double>("printed");
        QTest::addColumn<double>("printedTolerance");
        QTest::newRow("septic a") << "septic" << 0 << -101.0 << -101.0 << 1e-12;
        QTest::newRow("septic b") << "septic" << 1 << 0.0 << 0.0 << 1e-12;
        QTest::newRow("septic d") << "septic" << 3 << 0.0 << 0.0 << 1e-12;
        QTest::newRow("septic e") << "septic" << 4 << 35 * D / std::pow(T, 4) << 2.72 << 0.025;
        QTest::newRow("septic f") << "septic" << 5 << -84 * D / std::pow(T, 5) << -1.09 << 0.01;
        QTest::newRow("septic g") << "septic" << 6 << 70 * D / std::pow(T, 6) << 0.15 << 0.005;
        QTest::newRow("septic h") << "septic" << 7 << -20 * D / std::pow(T, 7) << -0.0072 << 1e-4;
        QTest::newRow("nonic a") << "nonic" << 0 << -101.0 << -101.0 << 1e-12;
        QTest::newRow("nonic e") << "nonic" << 4 << 0.0 << 0.0 << 1e-12;
        QTest::newRow("nonic f") << "nonic" << 5 << 126 * D / std::pow(T, 5) << 1.63 << 0.015;
        QTest::newRow("nonic g") << "nonic" << 6 << -420 * D / std::pow(T, 6) << -0.91 << 0.005;
        QTest::newRow("nonic h") << "nonic" << 7 << 540 * D / std::pow(T, 7) << 0.19 << 0.01;
        QTest::newRow("nonic i") << "nonic" << 8 << -315 * D / std::pow(T, 8) << -0.019 << 5e-4;
        QTest::newRow("nonic j") << "nonic" << 9 << 70 * D / std::pow(T, 9) << 0.0007 << 1e-5;
    }
    void jointFiveCoefficients()
    {
        QFETCH(QString, profile);
        QFETCH(int, power);
        QFETCH(double, closedForm);
        QFETCH(double, printed);
        QFETCH(double, printedTolerance);
        const Result<std::vector<double>> c = paperTrajectory(profile.toLatin1().constData()).coefficients(kPaperJoint);
        QVERIFY(c.ok());
        const double value = (*c)[static_cast<std::size_t>(power)];
        QVERIFY2(std::abs(value - closedForm) <= 1e-12 * (1.0 + std::abs(closedForm)),
                 qPrintable(QString::number(value, 'g', 15)));
        QVERIFY2(std::abs(value - printed) <= printedTolerance, qPrintable(QString::number(value, 'g', 15)));
    }

    // Rest-to-rest peak factors (NOTES.md): velocity x D/T, acceleration x D/T^2.
    void restPeakFactors_data()
    {
        QTest::addColumn<int>("order");
        QTest::addColumn<double>("velocity");
        QTest::addColumn<double>("accel");
        QTest::addColumn<double>("accelTolerance");
        QTest::newRow("cubic") << 3 << 1.5 << 6.0 << 1e-9;
        QTest::newRow("quintic") << 5 << 1.875 << 10.0 / std::sqrt(3.0) << 1e-9;
        QTest::newRow("septic") << 7 << 2.1875 << 7.513 << 5e-4;
        QTest::newRow("nonic") << 9 << 2.4609375 << 9.372 << 5e-4;
    }
    void restPeakFactors()
    {
        QFETCH(int, order);
        QFETCH(double, velocity);
        QFETCH(double, accel);
        QFETCH(double, accelTolerance);
        const RestPeakFactors &f = PolynomialBasis::instance().restPeaks(order);
        QVERIFY2(std::abs(f.velocity - velocity) < 1e-9, qPrintable(QString::number(f.velocity, 'g', 12)));
        QVERIFY2(std::abs(f.acceleration - accel) < accelTolerance, qPrintable(QString::number(f.acceleration, 'g', 12)));

        // The same factors from a real plan of joint 5 (the metrics path).
        const TrajectoryMetrics m = computeMetrics(*planTrajectory(paperInput(ProfileSpec{ProfileKind::Polynomial, order})));
        QVERIFY(std::abs(m.joints[kPaperJoint].velocity.value - velocity * D / T) < 1e-9);
        QVERIFY(std::abs(m.joints[kPaperJoint].acceleration.value - f.acceleration * D / (T * T)) < 1e-9);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestPaperProfiles)
#include "tst_paperprofiles.moc"
