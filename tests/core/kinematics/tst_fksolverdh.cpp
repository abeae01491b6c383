// Forward kinematics and the Jacobian against hand calculations and finite differences.

#include "common/testmain.h"
#include "kinematicstestsupport.h"
#include "kinematics/fksolverdh.h"
#include "kinematics/jacobiansolverdh.h"
#include "robot/robotconfig.h"

#include <Eigen/Geometry>
#include <QtTest/QtTest>

#include <cmath>
#include <random>

Q_DECLARE_METATYPE(spoonbot::JointVector)
Q_DECLARE_METATYPE(Eigen::Vector3d)

using namespace spoonbot;
using spoonbot::test::joints;
using spoonbot::test::randomWithinLimits;

namespace {

//! The paper's eqs. (14)-(16) with their sign slips fixed: an independent closed form.
Eigen::Vector3d closedFormTipMm(const JointVector &qDeg)
{
    const double lengths[4] = {140, 120, 100, 80};
    double phi = 0.0, reach = 0.0, drop = 0.0;
    for (int k = 0; k < 4; ++k) {
        phi += degToRad(qDeg[k + 1]);
        reach += lengths[k] * std::cos(phi);
        drop += lengths[k] * std::sin(phi);
    }
    const double t1 = degToRad(qDeg[0]);
    return {reach * std::cos(t1), reach * std::sin(t1), 50.0 - drop};
}

} // namespace

class TestFkSolverDh : public QObject
{
    Q_OBJECT

private slots:
    void spoonPoseMatchesHandCalculation_data()
    {
        QTest::addColumn<JointVector>("qDeg");
        QTest::addColumn<Eigen::Vector3d>("tipMm");
        QTest::addColumn<double>("pitchDeg");
        QTest::addColumn<Eigen::Vector3d>("upNormal");
        // Erratum: the paper's eq. (10) prints (-130, 0, -320) for Table II's initial angles.
        QTest::newRow("Table II initial: hanging down, spoon level")
            << joints(180, 90, 0, 0, -90) << Eigen::Vector3d(-80, 0, -310) << 0.0 << Eigen::Vector3d(0, 0, 1);
        QTest::newRow("Table II final")
            << joints(180, 120, 40, 20, -10) << Eigen::Vector3d(361.547734735286, 0, -126.177827942256) << -10.0
            << Eigen::Vector3d(-0.173648177667, 0, -0.984807753012);
        QTest::newRow("zero: stretched out level")
            << joints(0, 0, 0, 0, 0) << Eigen::Vector3d(440, 0, 50) << 0.0 << Eigen::Vector3d(0, 0, 1);
        QTest::newRow("Table III final (eq. 11 prints 332.8, 0, -102)")
            << joints(0, 76, -69, -6, 0) << Eigen::Vector3d(332.947188709063, 0, -103.607156045968) << -1.0
            << Eigen::Vector3d(0.017452406437, 0, 0.999847695156);
        QTest::newRow("Table III initial: handle points back to the axis")
            << joints(-12.5, 120, 0, 0, -101) << Eigen::Vector3d(-101.884800480361, 22.587316470937, -287.814597718970)
            << -161.0 << Eigen::Vector3d(0.317850889242, -0.070465845661, 0.945518575599);
        QTest::newRow("side pose") << joints(90, 45, -30, 60, -45) << Eigen::Vector3d(0, 310.069985333812, -216.645817407326)
                                   << -30.0 << Eigen::Vector3d(0, 0.5, 0.866025403784);
    }

    void spoonPoseMatchesHandCalculation()
    {
        QFETCH(JointVector, qDeg);
        QFETCH(Eigen::Vector3d, tipMm);
        QFETCH(double, pitchDeg);
        QFETCH(Eigen::Vector3d, upNormal);
        const FkSolverDh fk(defaultRobotModel());
        const SpoonPose pose = fk.jntToSpoon(qDeg);
        QVERIFY2((pose.tipMm - tipMm).norm() < 1e-9, qPrintable(QString("tip %1 %2 %3").arg(pose.tipMm.x())
                                                                     .arg(pose.tipMm.y()).arg(pose.tipMm.z())));
        QVERIFY2(std::abs(pose.pitchDeg - pitchDeg) < 1e-9, qPrintable(QString::number(pose.pitchDeg, 'g', 15)));
        QVERIFY((pose.upNormal - upNormal).norm() < 1e-9);
        QVERIFY((fk.jntToCart(qDeg).matrix() - pose.T_base_tool.matrix()).norm() < 1e-12);
    }

    void framesFollowTheDhTable()
    {
        const FkSolverDh fk(defaultRobotModel());
        LinkFrames T_base_link;
        fk.jntToFrames(joints(180, 90, 0, 0, -90), T_base_link);
        const Eigen::Vector3d origins[6] = {{0, 0, 0}, {0, 0, 50}, {0, 0, -90}, {0, 0, -210}, {0, 0, -310},
                                            {-80, 0, -310}};
        for (std::size_t i = 0; i < 6; ++i)
            QVERIFY2((T_base_link[i].translation() - origins[i]).norm() < 1e-9, qPrintable(QString::number(i)));
        // Joints 2-5 turn about the horizontal normal of the arm's plane.
        for (std::size_t i = 1; i < 5; ++i)
            QVERIFY(std::abs(T_base_link[i].linear().col(2).z()) < 1e-12);
    }

    void tipMatchesClosedFormAtRandomAngles()
    {
        const RobotModel model = defaultRobotModel();
        const FkSolverDh fk(model);
        std::mt19937 rng(test::propertySeed());
        for (int n = 0; n < test::propertyCases(); ++n) {
            const JointVector q = randomWithinLimits(model, rng);
            const SpoonPose pose = fk.jntToSpoon(q);
            QVERIFY((pose.tipMm - closedFormTipMm(q)).norm() < 1e-9);
            // Pitch is minus the sum of the pitch joints, seen from the side the tip is on.
            const double phi = q[1] + q[2] + q[3] + q[4];
            const double reachSign = std::cos(degToRad(q[0])) * pose.tipMm.x() + std::sin(degToRad(q[0])) * pose.tipMm.y();
            const double expected = reachSign >= 0.0 ? -phi : 180.0 + phi;
            QVERIFY2(std::abs(std::remainder(pose.pitchDeg - expected, 360.0)) < 1e-9,
                     qPrintable(QString("case %1 pitch %2 expected %3").arg(n).arg(pose.pitchDeg).arg(expected)));
            QVERIFY(std::abs(pose.upNormal.norm() - 1.0) < 1e-12);
        }
    }

    void jacobianMatchesFiniteDifferences()
    {
        const RobotModel model = defaultRobotModel();
        const FkSolverDh fk(model);
        const JacobianSolverDh jac(model);
        std::mt19937 rng(test::propertySeed() + 1);
        const double hDeg = 1e-5;
        for (int n = 0; n < test::propertyCases(); ++n) {
            const JointVector q = randomWithinLimits(model, rng);
            SpoonJacobian J;
            jac.jntToJac(q, J);
            for (int i = 0; i < kJointCount; ++i) {
                JointVector qPlus = q, qMinus = q;
                qPlus[i] += hDeg;
                qMinus[i] -= hDeg;
                const Eigen::Isometry3d Tp = fk.jntToCart(qPlus), Tm = fk.jntToCart(qMinus);
                const Eigen::Vector3d linear = (Tp.translation() - Tm.translation()) / degToRad(2.0 * hDeg);
                const Eigen::AngleAxisd turn(Tp.linear() * Tm.linear().transpose());
                const Eigen::Vector3d angular = turn.axis() * turn.angle() / degToRad(2.0 * hDeg);
                QVERIFY2((J.col(i).head<3>() - linear).norm() < 1e-5,
                         qPrintable(QString("case %1 joint %2 linear").arg(n).arg(i + 1)));
                QVERIFY2((J.col(i).tail<3>() - angular).norm() < 1e-7,
                         qPrintable(QString("case %1 joint %2 angular").arg(n).arg(i + 1)));
            }
        }
    }
};

SPOONBOT_TEST_MAIN_CORE(TestFkSolverDh)
#include "tst_fksolverdh.moc"
