// Cartesian lines: the tip stays on the line and the pitch constant between the IK nodes;
// unreachable lines fail with the reason.

#include "common/testmain.h"
#include "cycle/cartesianline.h"
#include "cycle/planlimits.h"
#include "robot/robotconfig.h"

#include <QtTest/QTest>

using namespace spoonbot;

namespace {

JointVector exampleBowl()
{
    JointVector q;
    q << 60.0, 111.16, -78.689, -5.718, -26.753;
    return q;
}

//! The line of the current tipStaysOnTheLine row from the example bowl pose, 30 mm/s.
CartesianLineInput rowLine(const FkSolverDh &fk)
{
    QFETCH(double, dx);
    QFETCH(double, dy);
    QFETCH(double, dz);
    QFETCH(QString, profile);
    CartesianLineInput in;
    in.startDeg = exampleBowl();
    in.goalMm = fk.jntToSpoon(exampleBowl()).tipMm + Eigen::Vector3d(dx, dy, dz);
    in.profile = *parseProfile(profile.toStdString());
    in.limits = PathLimits{30.0, 100.0, 1000.0};
    return in;
}

} // namespace

class TestCartesianLine : public QObject
{
    Q_OBJECT

private slots:
    void tipStaysOnTheLine_data()
    {
        QTest::addColumn<double>("dx");
        QTest::addColumn<double>("dy");
        QTest::addColumn<double>("dz");
        QTest::addColumn<QString>("profile");
        QTest::newRow("down 20 mm quintic") << 0.0 << 0.0 << -20.0 << "quintic";
        QTest::newRow("out 30 mm scurve") << 20.0 << 22.0 << 0.0 << "scurve";
        QTest::newRow("diagonal 40 mm lspb") << -20.0 << 10.0 << 30.0 << "lspb";
        QTest::newRow("up 10 mm cycloidal") << 0.0 << 0.0 << 10.0 << "cycloidal";
    }
    void tipStaysOnTheLine()
    {
        const RobotModel model = defaultRobotModel();
        CartesianLinePlanner planner(model);
        const FkSolverDh fk(model);
        const SpoonPose start = fk.jntToSpoon(exampleBowl());
        const CartesianLineInput in = rowLine(fk);
        const Result<CartesianPiece> piece = planner.planLine(in);
        QVERIFY2(piece.ok(), piece.error().message.c_str());
        const Eigen::Vector3d direction = (in.goalMm - start.tipMm).normalized();
        double worstMm = 0.0;
        double worstDeg = 0.0;
        double fastest = 0.0;
        for (double t = 0.0; t <= piece->durationS(); t += 1e-3) {
            const SpoonPose pose = fk.jntToSpoon(piece->at(t).q);
            const Eigen::Vector3d offset = pose.tipMm - start.tipMm;
            worstMm = std::max(worstMm, (offset - offset.dot(direction) * direction).norm());
            worstDeg = std::max(worstDeg, std::abs(pose.pitchDeg - start.pitchDeg));
            fastest = std::max(fastest, piece->pathAt(t).vDegS);
        }
        QVERIFY2(worstMm < 0.1, qPrintable(QString::number(worstMm)));
        QVERIFY2(worstDeg < 0.1, qPrintable(QString::number(worstDeg)));
        QVERIFY(fastest <= 30.0 * (1 + 1e-9));
        QVERIFY((fk.jntToSpoon(piece->at(piece->durationS()).q).tipMm - in.goalMm).norm() < 1e-6);
        QVERIFY(piece->at(0.0).v.isZero(1e-12));
        QVERIFY(piece->at(piece->durationS()).v.isZero(1e-9));
    }

    void boundsCoverTheSampledMotion_data() { tipStaysOnTheLine_data(); }
    void boundsCoverTheSampledMotion()
    {
        const RobotModel model = defaultRobotModel();
        CartesianLinePlanner planner(model);
        const Result<CartesianPiece> piece = planner.planLine(rowLine(FkSolverDh(model)));
        QVERIFY2(piece.ok(), piece.error().message.c_str());
        const CartesianPieceBounds bounds = piece->bounds();
        const int rates = boundedRates(SegmentMotion(*piece));
        JointVector lowest = piece->at(0.0).q;
        JointVector highest = lowest;
        JointVector fastest = JointVector::Zero();
        for (double t = 0.0; t <= piece->durationS(); t += 1e-4) {
            const JointState s = piece->at(t);
            lowest = lowest.cwiseMin(s.q);
            highest = highest.cwiseMax(s.q);
            fastest = fastest.cwiseMax(s.v.cwiseAbs());
            for (int j = 0; j < kJointCount; ++j) {
                QVERIFY(std::abs(s.v[j]) <= bounds.velocityDegS[j] * (1.0 + 1e-12));
                QVERIFY(std::abs(s.a[j]) <= bounds.accelDegS2[j] * (1.0 + 1e-12));
                QVERIFY(rates < 3 || std::abs(s.j[j]) <= bounds.jerkDegS3[j] * (1.0 + 1e-12));
            }
        }
        // The position range is exact, not a bound: the dense samples reach it.
        QVERIFY((lowest - bounds.lowestDeg).cwiseAbs().maxCoeff() < 1e-6);
        QVERIFY((highest - bounds.highestDeg).cwiseAbs().maxCoeff() < 1e-6);
        // Useful as a bound: within a few times the true velocity peak of the moving joints.
        for (int j = 0; j < kJointCount; ++j)
            QVERIFY(bounds.velocityDegS[j] <= 3.0 * fastest[j] + 1e-9);
    }

    void unreachableLinesFailWithTheReason_data()
    {
        QTest::addColumn<double>("dz");
        QTest::addColumn<double>("speed");
        QTest::addColumn<QStringList>("codes");
        QTest::addColumn<QString>("needle");
        // The edge of the reach is singular, so a line leaving it fails there or just beyond.
        QTest::newRow("beyond reach") << -600.0 << 30.0 << QStringList{"singular", "out_of_reach"} << "line at s = ";
        QTest::newRow("too fast for the joints") << -60.0 << 3000.0 << QStringList{"joint_limit"} << "slow the tip along line";
    }
    void unreachableLinesFailWithTheReason()
    {
        QFETCH(double, dz);
        QFETCH(double, speed);
        QFETCH(QStringList, codes);
        QFETCH(QString, needle);
        const RobotModel model = defaultRobotModel();
        CartesianLinePlanner planner(model);
        CartesianLineInput in;
        in.startDeg = exampleBowl();
        in.goalMm = FkSolverDh(model).jntToSpoon(exampleBowl()).tipMm + Eigen::Vector3d(0, 0, dz);
        in.limits = PathLimits{speed, 1e5, 1e7};
        const Result<CartesianPiece> piece = planner.planLine(in);
        QVERIFY(!piece.ok());
        QVERIFY2(codes.contains(errorCodeName(piece.error().code)), piece.error().message.c_str());
        QVERIFY2(QString::fromStdString(piece.error().message).contains(needle), piece.error().message.c_str());
    }
};

SPOONBOT_TEST_MAIN_CORE(TestCartesianLine)
#include "tst_cartesianline.moc"
