// Spoon IK: round trips, the seed criterion, and honest failures.

#include "common/testmain.h"
#include "kinematicstestsupport.h"
#include "kinematics/fksolverdh.h"
#include "kinematics/iksolverspoonsearch.h"
#include "robot/robotconfig.h"

#include <QtTest/QtTest>

#include <cmath>
#include <limits>
#include <random>

Q_DECLARE_METATYPE(spoonbot::RobotModel)
Q_DECLARE_METATYPE(Eigen::Vector3d)

using namespace spoonbot;
using spoonbot::test::joints;
using spoonbot::test::randomWithinLimits;

namespace {

// Compare the stable names: a failure then prints "joint_limit" rather than a number.
QString codeOf(const Error &error)
{
    return QString::fromLatin1(errorCodeName(error.code));
}


SpoonTarget targetOf(const FkSolverDh &fk, const JointVector &q)
{
    const SpoonPose pose = fk.jntToSpoon(q);
    return SpoonTarget{pose.tipMm, pose.pitchDeg};
}

//! The solver's documented criterion, recomputed here.
double seedCost(const RobotModel &m, const JointVector &q, const JointVector &seed)
{
    double cost = 0.0;
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits &l = m.limits[static_cast<std::size_t>(i)];
        const double e = (q[i] - seed[i]) / (l.maxDeg - l.minDeg);
        cost += e * e;
    }
    return cost;
}

bool withinLimits(const RobotModel &m, const JointVector &q)
{
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits &l = m.limits[static_cast<std::size_t>(i)];
        if (!(q[i] >= l.minDeg - 1e-9 && q[i] <= l.maxDeg + 1e-9))
            return false;
    }
    return true;
}

RobotModel offsetSpoonModel()
{
    RobotModel m = defaultRobotModel();
    const double a = degToRad(20.0);
    m.tool.tipMm = {30.0, 5.0, 0.0};
    m.tool.forward = {std::cos(a), std::sin(a), 0.0};
    m.tool.upNormal = {std::sin(a), -std::cos(a), 0.0};
    m.dh[2].thetaOffsetDeg = 10.0;
    return m;
}

} // namespace

class TestIkSolverSpoonSearch : public QObject
{
    Q_OBJECT

private slots:
    void roundTripFromPerturbedSeed_data()
    {
        QTest::addColumn<RobotModel>("model");
        QTest::addColumn<bool>("seeded");
        QTest::newRow("paper arm, seeded") << defaultRobotModel() << true;
        QTest::newRow("paper arm, no seed") << defaultRobotModel() << false;
        QTest::newRow("offset spoon and joint-3 offset, seeded") << offsetSpoonModel() << true;
    }

    void roundTripFromPerturbedSeed()
    {
        QFETCH(RobotModel, model);
        QFETCH(bool, seeded);
        const FkSolverDh fk(model);
        IkSolverSpoonSearch ik(model);
        QVERIFY(ik.modelStatus().ok());
        std::mt19937 rng(test::propertySeed());
        std::uniform_real_distribution<double> noiseDeg(-10.0, 10.0);
        for (int n = 0; n < test::propertyCases(); ++n) {
            const JointVector q = randomWithinLimits(model, rng);
            JointVector seed = q;
            for (int i = 0; i < kJointCount; ++i)
                seed[i] += noiseDeg(rng);
            const SpoonTarget target = targetOf(fk, q);
            const Result<JointVector> r = seeded ? ik.cartToJnt(target, seed) : ik.cartToJnt(target);
            QVERIFY2(r.ok(), qPrintable(QString("case %1: %2").arg(n).arg(r.error().message.c_str())));
            const SpoonPose pose = fk.jntToSpoon(*r);
            QVERIFY((pose.tipMm - target.tipMm).norm() < 1e-6);
            QVERIFY(std::abs(std::remainder(pose.pitchDeg - target.pitchDeg, 360.0)) < 1e-6);
            QVERIFY(withinLimits(model, *r));
            QVERIFY(ik.diagnostics().residualMm < 1e-6);
            // The criterion: no worse than the known solution q for this seed.
            if (seeded)
                QVERIFY2(seedCost(model, *r, seed) <= seedCost(model, q, seed) + 1e-9,
                         qPrintable(QString("case %1: cost %2 > %3").arg(n).arg(seedCost(model, *r, seed))
                                        .arg(seedCost(model, q, seed))));
        }
    }

    void seedCriterionExactCases_data()
    {
        QTest::addColumn<RobotModel>("model");
        QTest::addColumn<JointVector>("qDeg");
        QTest::addColumn<JointVector>("seedDeg");
        // Case 4043 of the offset-spoon property run at --cases 5000: joints 2-4 nearly straight,
        // the lambda interval 7 deg wide, the optimum just inside its reach end. Sampling only the
        // two ends returned cost 0.00310009, 0.2% above this pose's 0.00309381.
        QTest::newRow("offset spoon, optimum at a reach end")
            << offsetSpoonModel()
            << joints(40.806033131330778, 150.29127062751093, -9.9629151378288441, 4.8203352633298238,
                      -44.364484071586332)
            << joints(40.43624374071841, 142.93881941264297, -7.6655731641402998, 10.183682518410359,
                      -40.896492540742123);
        // Case 2732 of the offset-spoon run at --cases 5000 --seed 8: the seed puts joint 2 6 deg
        // below its lower limit, so the cost falls toward a stationary point beyond it from both
        // neighbouring samples. Returning that segment's feasible sample gave 0.0065676, 8.6%
        // above this pose's 0.00604957; the optimum is where joint 2 reaches its limit.
        QTest::newRow("offset spoon, minimum beyond a limit")
            << offsetSpoonModel() << joints(14.7212317063, 0.431423483732, -6.27659784316, 3.64015610257, -78.1171993333)
            << joints(9.95643496261, -6.25878355533, -6.34891805814, -5.03500029279, -85.7062775637);
    }

    void seedCriterionExactCases()
    {
        QFETCH(RobotModel, model);
        QFETCH(JointVector, qDeg);
        QFETCH(JointVector, seedDeg);
        IkSolverSpoonSearch ik(model);
        const Result<JointVector> r = ik.cartToJnt(targetOf(FkSolverDh(model), qDeg), seedDeg);
        QVERIFY2(r.ok(), r.error().message.c_str());
        QVERIFY(withinLimits(model, *r));
        QVERIFY2(seedCost(model, *r, seedDeg) <= seedCost(model, qDeg, seedDeg) + 1e-9,
                 qPrintable(QString("cost %1 > %2").arg(seedCost(model, *r, seedDeg), 0, 'g', 9)
                                .arg(seedCost(model, qDeg, seedDeg), 0, 'g', 9)));
    }

    void seedThatSolvesIsReturned()
    {
        const RobotModel model = defaultRobotModel();
        const FkSolverDh fk(model);
        IkSolverSpoonSearch ik(model);
        std::mt19937 rng(test::propertySeed() + 7);
        for (int n = 0; n < test::propertyCases(); ++n) {
            const JointVector q = randomWithinLimits(model, rng);
            const Result<JointVector> r = ik.cartToJnt(targetOf(fk, q), q);
            QVERIFY2(r.ok(), r.error().message.c_str());
            QVERIFY2((*r - q).cwiseAbs().maxCoeff() < 1e-6,
                     qPrintable(QString("case %1: max joint error %2 deg").arg(n).arg((*r - q).cwiseAbs().maxCoeff())));
        }
    }

    void paperPosesAreFixedPoints_data()
    {
        QTest::addColumn<JointVector>("qDeg");
        QTest::newRow("Table II initial") << joints(180, 90, 0, 0, -90);
        QTest::newRow("Table II final") << joints(180, 120, 40, 20, -10);
        QTest::newRow("Table III initial") << joints(-12.5, 120, 0, 0, -101);
        QTest::newRow("Table III final") << joints(0, 76, -69, -6, 0);
        QTest::newRow("Table IV final") << joints(0.5, 76, -69, -6, 0.5);
    }

    void paperPosesAreFixedPoints()
    {
        QFETCH(JointVector, qDeg);
        const RobotModel model = defaultRobotModel();
        IkSolverSpoonSearch ik(model);
        const Result<JointVector> r = ik.cartToJnt(targetOf(FkSolverDh(model), qDeg), qDeg);
        QVERIFY2(r.ok(), r.error().message.c_str());
        QVERIFY((*r - qDeg).cwiseAbs().maxCoeff() < 1e-6);
    }

    void unreachableTargetsFail_data()
    {
        QTest::addColumn<RobotModel>("model");
        QTest::addColumn<Eigen::Vector3d>("tipMm");
        QTest::addColumn<double>("pitchDeg");
        QTest::addColumn<QString>("code");
        QTest::addColumn<QString>("expected");
        const RobotModel paper = defaultRobotModel();
        // Wrist 920 mm from the shoulder, the chain reaches 360 mm.
        QTest::newRow("far level") << paper << Eigen::Vector3d(1000, 0, 50) << 0.0 << "out_of_reach"
                                   << "is 560 mm beyond reach";
        // On the base axis, 450 mm above the shoulder, handle up: wrist 370 mm away.
        QTest::newRow("above the axis") << paper << Eigen::Vector3d(0, 0, 500) << 90.0 << "out_of_reach"
                                        << "is 10 mm beyond reach";
        // In reach, but joint 2 keeps the upper arm at or below the horizontal.
        QTest::newRow("straight up") << paper << Eigen::Vector3d(0, 0, 400) << 90.0 << "joint_limit"
                                     << "is reachable only outside the joint";
        RobotModel narrowBase = paper;
        narrowBase.limits[0].maxDeg = 100.0;
        narrowBase.homeDeg[0] = 0.0;
        QTest::newRow("joint 1 cannot face it") << narrowBase << Eigen::Vector3d(-200, 200 * std::sqrt(3.0), -100)
                                                << 0.0 << "joint_limit" << "needs joint 1 at 120 deg; limits are [-15, 100] deg";
        QTest::newRow("NaN") << paper << Eigen::Vector3d(std::nan(""), 0, 0) << 0.0 << "invalid_argument"
                             << "is not finite";
    }

    void unreachableTargetsFail()
    {
        QFETCH(RobotModel, model);
        QFETCH(Eigen::Vector3d, tipMm);
        QFETCH(double, pitchDeg);
        QFETCH(QString, code);
        QFETCH(QString, expected);
        IkSolverSpoonSearch ik(model);
        const Result<JointVector> r = ik.cartToJnt(SpoonTarget{tipMm, pitchDeg});
        QVERIFY(!r.ok());
        QCOMPARE(codeOf(r.error()), code);
        QVERIFY2(r.error().message.find(expected.toStdString()) != std::string::npos, r.error().message.c_str());
    }

    void outOfLimitConfigurationsFailWithJointLimit()
    {
        // A pose whose joint 3 is beyond its limit: the target is in reach, yet any solution
        // must break a limit unless another configuration exists (then it must be in limits).
        const RobotModel model = defaultRobotModel();
        const FkSolverDh fk(model);
        IkSolverSpoonSearch ik(model);
        std::mt19937 rng(test::propertySeed() + 3);
        int jointLimitCount = 0;
        for (int n = 0; n < test::propertyCases(); ++n) {
            JointVector q = randomWithinLimits(model, rng);
            q[2] = std::uniform_real_distribution<double>(100.0, 170.0)(rng);
            const SpoonTarget target = targetOf(fk, q);
            const Result<JointVector> r = ik.cartToJnt(target);
            if (r.ok()) {
                QVERIFY(withinLimits(model, *r));
                QVERIFY((fk.jntToSpoon(*r).tipMm - target.tipMm).norm() < 1e-6);
            } else {
                QCOMPARE(codeOf(r.error()), QString("joint_limit"));
                QVERIFY(r.error().joint >= 0);
                ++jointLimitCount;
            }
        }
        QVERIFY(jointLimitCount > 0);
    }

    void unsupportedModelIsRefused()
    {
        RobotModel m = defaultRobotModel();
        m.dh[2].alphaDeg = 10.0;
        IkSolverSpoonSearch ik(m);
        QCOMPARE(codeOf(ik.modelStatus().error()), QString("invalid_argument"));
        const Result<JointVector> r = ik.cartToJnt(SpoonTarget{Eigen::Vector3d(300, 0, -100), 0.0});
        QVERIFY(r.error().message.find("joints[2].dh.alpha_deg is 10 deg") != std::string::npos);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestIkSolverSpoonSearch)
#include "tst_iksolverspoonsearch.moc"
