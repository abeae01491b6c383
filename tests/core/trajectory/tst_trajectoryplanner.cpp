#include "common/testmain.h"
#include "trajectory/metrics.h"
#include "trajectory/planner.h"
#include "trajectorytestsupport.h"

#include <QtTest/QTest>

#include <cmath>
#include <functional>
#include <limits>

using namespace spoonbot;
using namespace spoonbot::test;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

struct BadInput
{
    const char *name;
    std::function<void(TrajectoryInput &)> spoil;
    ErrorCode code;
    int joint; //!< 0-based, -1 for none
    const char *mentions;
};

const std::vector<BadInput> &badInputs()
{
    static const std::vector<BadInput> cases{
        {"NaN start", [](TrajectoryInput &in) { in.startDeg[1] = nan; }, ErrorCode::InvalidArgument, 1,
         "start position of joint 2 is nan deg"},
        {"inf goal", [](TrajectoryInput &in) { in.goalDeg[4] = inf; }, ErrorCode::InvalidArgument, 4,
         "goal position of joint 5 is inf deg"},
        {"NaN v0", [](TrajectoryInput &in) { in.boundary.v0[2] = nan; }, ErrorCode::InvalidArgument, 2,
         "start velocity (v0) of joint 3 is nan deg/s"},
        {"NaN snap", [](TrajectoryInput &in) { in.boundary.sf[0] = nan; }, ErrorCode::InvalidArgument, 0,
         "end snap (sf) of joint 1 is nan deg/s^4"},
        {"NaN limit", [](TrajectoryInput &in) { in.limits[3].maxJerkDegS3 = nan; }, ErrorCode::InvalidArgument, 3,
         "max jerk of joint 4 is nan deg/s^3"},
        {"NaN duration", [](TrajectoryInput &in) { in.durationS = nan; }, ErrorCode::InvalidArgument, -1,
         "duration is nan s"},
        {"zero duration", [](TrajectoryInput &in) { in.durationS = 0.0; }, ErrorCode::InvalidArgument, -1,
         "duration is 0 s; must be > 0"},
        {"negative duration", [](TrajectoryInput &in) { in.durationS = -2.0; }, ErrorCode::InvalidArgument, -1,
         "duration is -2 s; must be > 0"},
        {"negative velocity limit", [](TrajectoryInput &in) { in.limits[2].maxVelocityDegS = -2.0; },
         ErrorCode::InvalidArgument, 2, "max velocity of joint 3 is -2 deg/s; must be > 0"},
        {"zero accel limit", [](TrajectoryInput &in) { in.limits[0].maxAccelDegS2 = 0.0; },
         ErrorCode::InvalidArgument, 0, "max acceleration of joint 1 is 0 deg/s^2; must be > 0"},
        {"inverted position limits", [](TrajectoryInput &in) { in.limits[1].minDeg = 200.0; },
         ErrorCode::InvalidArgument, 1, "position limits of joint 2 are [200, 180] deg"},
        {"order 0", [](TrajectoryInput &in) { in.profile = ProfileSpec{ProfileKind::Polynomial, 0}; },
         ErrorCode::InvalidArgument, -1, "polynomial order is 0; must be 1..15"},
        {"order 16", [](TrajectoryInput &in) { in.profile = ProfileSpec{ProfileKind::Polynomial, 16}; },
         ErrorCode::InvalidArgument, -1, "polynomial order is 16"},
        {"start outside limits", [](TrajectoryInput &in) { in.limits[1].maxDeg = 100.0; },
         ErrorCode::JointLimit, 1, "start position of joint 2 is 120 deg; outside the limits [-180, 100] deg"},
        {"goal outside limits", [](TrajectoryInput &in) { in.limits[2].minDeg = -60.0; },
         ErrorCode::JointLimit, 2, "goal position of joint 3 is -69 deg; outside the limits [-60, 180] deg"},
        {"v0 above limit", [](TrajectoryInput &in) { in.limits[0].maxVelocityDegS = 10.0; in.boundary.v0[0] = 12.0; },
         ErrorCode::JointLimit, 0, "start velocity (v0) of joint 1 is 12 deg/s; limit is 10 deg/s"},
        {"af above limit", [](TrajectoryInput &in) { in.limits[4].maxAccelDegS2 = 10.0; in.boundary.af[4] = -11.0; },
         ErrorCode::JointLimit, 4, "end acceleration (af) of joint 5 is -11 deg/s^2; limit is 10 deg/s^2"},
        {"cubic with a0", [](TrajectoryInput &in) { in.profile = *parseProfile("cubic"); in.boundary.a0[1] = 3.0; },
         ErrorCode::Infeasible, 1, "cubic (order 3) cannot meet the start acceleration (a0) of joint 2 is 3 deg/s^2; it needs order >= 4"},
        {"parabolic with vf", [](TrajectoryInput &in) { in.profile = *parseProfile("parabolic"); in.boundary.vf[3] = 1.0; },
         ErrorCode::Infeasible, 3, "parabolic (order 2) cannot meet the end velocity (vf) of joint 4 is 1 deg/s; it needs order >= 3"},
        {"septic with jf ok, snap not", [](TrajectoryInput &in) { in.profile = *parseProfile("septic"); in.boundary.jf[0] = 1.0; in.boundary.s0[0] = 1.0; },
         ErrorCode::Infeasible, 0, "septic (order 7) cannot meet the start snap (s0) of joint 1"},
        {"lspb with v0", [](TrajectoryInput &in) { in.profile = *parseProfile("lspb"); in.boundary.v0[2] = 1.0; },
         ErrorCode::Infeasible, 2, "trapezoidal is rest-to-rest only; start velocity (v0) of joint 3 is 1 deg/s"},
        {"scurve with af", [](TrajectoryInput &in) { in.profile = *parseProfile("scurve"); in.boundary.af[2] = 1.0; },
         ErrorCode::Infeasible, 2, "scurve meets only v0, a0 and vf; end acceleration (af) of joint 3"},
    };
    return cases;
}

TrajectoryInput singleJoint(const char *profile, double deltaDeg, JointLimits limits)
{
    TrajectoryInput in;
    in.profile = *parseProfile(profile);
    in.goalDeg[0] = deltaDeg;
    for (JointLimits &l : in.limits)
        l = limits;
    return in;
}

} // namespace

class TestTrajectoryPlanner : public QObject
{
    Q_OBJECT

private slots:
    void badInputIsRejected_data()
    {
        QTest::addColumn<int>("index");
        for (std::size_t i = 0; i < badInputs().size(); ++i)
            QTest::newRow(badInputs()[i].name) << static_cast<int>(i);
    }
    void badInputIsRejected()
    {
        QFETCH(int, index);
        const BadInput &bad = badInputs()[static_cast<std::size_t>(index)];
        TrajectoryInput in = paperInput(*parseProfile("nonic"));
        bad.spoil(in);
        const Result<Trajectory> tr = planTrajectory(in);
        QVERIFY(!tr.ok());
        QCOMPARE(tr.error().code, bad.code);
        QCOMPARE(tr.error().joint, bad.joint);
        QVERIFY2(tr.error().message.find(bad.mentions) != std::string::npos, tr.error().message.c_str());
    }

    // Refusals start just outside: a move may start and end exactly on its position limits.
    void positionLimitsThemselvesAreAllowed()
    {
        TrajectoryInput in = paperInput(*parseProfile("quintic"));
        for (int j = 0; j < kJointCount; ++j) {
            in.startDeg[j] = in.limits[static_cast<std::size_t>(j)].minDeg;
            in.goalDeg[j] = in.limits[static_cast<std::size_t>(j)].maxDeg;
        }
        const Result<Trajectory> up = planTrajectory(in);
        QVERIFY2(up.ok(), up.ok() ? "" : up.error().message.c_str());
        std::swap(in.startDeg, in.goalDeg);
        const Result<Trajectory> down = planTrajectory(in);
        QVERIFY2(down.ok(), down.ok() ? "" : down.error().message.c_str());
    }

    // Closed forms: LSPB T = D/V + V/A; S-curve (V J >= A^2, cruise reached) T = D/V + V/A + A/J;
    // cycloidal T = max(2 D / V, sqrt(2 pi D / A), cbrt(4 pi^2 D / J)).
    void shortestDurationMatchesClosedForm_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<double>("delta");
        QTest::addColumn<double>("expectedS");
        const double c = std::cbrt(4.0 * kPi * kPi * 90.0 / 480.0);
        QTest::newRow("lspb cruise") << "lspb" << 90.0 << 90.0 / 60.0 + 60.0 / 120.0;
        QTest::newRow("lspb triangle") << "lspb" << 20.0 << 2.0 * std::sqrt(20.0 / 120.0);
        QTest::newRow("scurve cruise") << "scurve" << 90.0 << 90.0 / 60.0 + 60.0 / 120.0 + 120.0 / 480.0;
        QTest::newRow("scurve jerk only") << "scurve" << 1.0 << 2.0 * 2.0 * std::cbrt(1.0 / (2.0 * 480.0));
        QTest::newRow("cycloidal") << "cycloidal" << 90.0 << std::max({3.0, std::sqrt(2 * kPi * 90.0 / 120.0), c});
        QTest::newRow("quintic") << "quintic" << 90.0 << std::max({1.875 * 90.0 / 60.0, std::sqrt(10 / std::sqrt(3.0) * 90.0 / 120.0), std::cbrt(60.0 * 90.0 / 480.0)});
        QTest::newRow("linear: velocity only") << "linear" << 90.0 << 90.0 / 60.0;
        QTest::newRow("parabolic: velocity only") << "parabolic" << 90.0 << 2.0 * 90.0 / 60.0;
        QTest::newRow("cubic: velocity and acceleration") << "cubic" << 90.0 << std::max(1.5 * 90.0 / 60.0, std::sqrt(6.0 * 90.0 / 120.0));
    }
    void shortestDurationMatchesClosedForm()
    {
        QFETCH(QString, profile);
        QFETCH(double, delta);
        QFETCH(double, expectedS);
        const Result<Trajectory> tr = planTrajectory(singleJoint(profile.toLatin1().constData(), delta, {-180, 180, 60, 120, 480}));
        QVERIFY2(tr.ok(), tr.ok() ? "" : tr.error().message.c_str());
        QVERIFY2(std::abs(tr->durationS() - expectedS) < 1e-9 * expectedS, qPrintable(QString::number(tr->durationS(), 'g', 15)));
        QVERIFY(std::abs(tr->at(tr->durationS()).q[0] - delta) < 1e-9);
    }

    // The S-curve sizes every joint by its own limits: joint 1 cruises at its vMax (1.516 s
    // alone), joint 4 is acceleration-bound, T = tj + sqrt(tj^2 + 4 d / aMax) with tj = aMax /
    // jMax. One "virtual joint" of the worst ratios would take 1.5 + 0.5 + 0.00012 s.
    void sCurveUsesEachJointsOwnLimits()
    {
        TrajectoryInput in;
        in.profile = *parseProfile("scurve");
        for (JointLimits &l : in.limits)
            l = JointLimits{-180.0, 180.0, 1e4, 1e4, 1e6};
        in.limits[0].maxVelocityDegS = 60.0;
        in.limits[3].maxAccelDegS2 = 120.0;
        in.goalDeg[0] = 90.0;
        in.goalDeg[3] = 90.0;
        const Result<Trajectory> tr = planTrajectory(in);
        QVERIFY(tr.ok());
        const double tj = 120.0 / 1e6;
        QVERIFY(std::abs(tr->durationS() - (tj + std::sqrt(tj * tj + 4.0 * 90.0 / 120.0))) < 1e-12);
        QVERIFY(computeMetrics(*tr).violations.empty());
    }

    // From a moving start to a moving goal: the states at 0 and T are the boundary's.
    void sCurveStartsAndEndsMoving()
    {
        TrajectoryInput in = singleJoint("scurve", 90.0, {-180, 180, 60, 120, 480});
        in.boundary.v0 << 30.0, -20.0, 0.0, 5.0, 0.0;
        in.boundary.a0 << -50.0, 0.0, 100.0, 0.0, 0.0;
        in.boundary.vf << 10.0, 0.0, -40.0, 0.0, 60.0;
        const Result<Trajectory> tr = planTrajectory(in);
        QVERIFY2(tr.ok(), tr.ok() ? "" : tr.error().message.c_str());
        const JointState start = tr->at(0.0);
        const JointState end = tr->at(tr->durationS());
        for (int i = 0; i < kJointCount; ++i) {
            QVERIFY(std::abs(start.v[i] - in.boundary.v0[i]) < 1e-12);
            QVERIFY(std::abs(start.a[i] - in.boundary.a0[i]) < 1e-12);
            QVERIFY(std::abs(end.q[i] - in.goalDeg[i]) < 1e-9);
            QVERIFY(std::abs(end.v[i] - in.boundary.vf[i]) < 1e-9);
            QVERIFY(std::abs(end.a[i]) < 1e-9);
        }
        QVERIFY(computeMetrics(*tr).violations.empty());
        in.durationS = 5.0;
        const Result<Trajectory> given = planTrajectory(in);
        QVERIFY(!given.ok());
        QCOMPARE(given.error().code, ErrorCode::Infeasible);
    }

    // All joints share the duration and the shape: a joint moving half as far peaks at half.
    void jointsAreSynchronised_data()
    {
        QTest::addColumn<QString>("profile");
        for (const char *p : {"lspb", "scurve", "cycloidal", "septic"})
            QTest::newRow(p) << p;
    }
    void jointsAreSynchronised()
    {
        QFETCH(QString, profile);
        TrajectoryInput in = singleJoint(profile.toLatin1().constData(), 90.0, {-180, 180, 60, 120, 480});
        in.goalDeg[3] = -45.0;
        const Trajectory tr = *planTrajectory(in);
        for (double t = 0.0; t <= tr.durationS(); t += tr.durationS() / 37.0) {
            const JointState s = tr.at(t);
            QVERIFY(std::abs(s.v[3] + 0.5 * s.v[0]) < 1e-9);
            QVERIFY(std::abs(s.a[3] + 0.5 * s.a[0]) < 1e-9);
        }
    }

    void nonRestBoundaryDurationIsSearched()
    {
        TrajectoryInput in = singleJoint("quintic", 30.0, {-180, 180, 60, 120, 480});
        in.boundary.v0[0] = 20.0;
        in.boundary.vf[0] = -10.0;
        const Result<Trajectory> tr = planTrajectory(in);
        QVERIFY(tr.ok());
        const TrajectoryMetrics m = computeMetrics(*tr);
        const JointMetrics &j = m.joints[0];
        const double use = std::max({j.velocity.value / 60.0, j.acceleration.value / 120.0, j.jerk.value / 480.0});
        QVERIFY2(use <= 1.0 + 1e-9 && use > 1.0 - 1e-6, qPrintable(QString::number(use, 'g', 12)));
        QCOMPARE(tr->at(0.0).v[0], 20.0);
        QVERIFY(std::abs(tr->at(tr->durationS()).v[0] + 10.0) < 1e-9);
    }

    void holdsOutsideTheSegment()
    {
        const Trajectory tr = *planTrajectory(paperInput(*parseProfile("parabolic")));
        const JointState before = tr.at(-1.0);
        const JointState atEnd = tr.at(6.0);
        const JointState after = tr.at(6.5);
        QCOMPARE(before.q, tr.input().startDeg);
        QVERIFY(before.v.isZero(0.0) && before.a.isZero(0.0) && before.j.isZero(0.0));
        QVERIFY(std::abs(atEnd.v[kPaperJoint] - 2 * kPaperDeltaDeg / 6.0) < 1e-9); // does not stop
        QVERIFY((after.q - tr.input().goalDeg).isZero(0.0));
        QVERIFY(after.v.isZero(0.0) && after.a.isZero(0.0) && after.j.isZero(0.0));
        QCOMPARE(tr.jointAt(kPaperJoint, 7.0).vDegS, 0.0);
    }

    void samplesAtARateEndAtTheDuration_data()
    {
        QTest::addColumn<double>("rateHz");
        QTest::addColumn<int>("count");
        QTest::newRow("50 Hz over 6 s") << 50.0 << 301;
        QTest::newRow("7 Hz over 6 s") << 7.0 << 43;
        QTest::newRow("0.1 Hz") << 0.1 << 2;
    }
    void samplesAtARateEndAtTheDuration()
    {
        QFETCH(double, rateHz);
        QFETCH(int, count);
        const Trajectory tr = *planTrajectory(paperInput(*parseProfile("septic")));
        const Result<std::vector<TimedJointState>> s = tr.sample(rateHz);
        QVERIFY(s.ok());
        QCOMPARE(static_cast<int>(s->size()), count);
        QCOMPARE(s->front().tS, 0.0);
        QCOMPARE(s->back().tS, 6.0);
        QVERIFY((s->back().state.q - tr.input().goalDeg).norm() < 1e-9);
        QVERIFY(std::abs((*s)[1].tS - 1.0 / rateHz) < 1e-12 || count == 2);
    }

    void badSampleRatesAreRejected_data()
    {
        QTest::addColumn<double>("rateHz");
        QTest::newRow("zero") << 0.0;
        QTest::newRow("negative") << -5.0;
        QTest::newRow("NaN") << std::numeric_limits<double>::quiet_NaN();
        QTest::newRow("too many samples") << 1e7;
    }
    void badSampleRatesAreRejected()
    {
        QFETCH(double, rateHz);
        const Result<std::vector<TimedJointState>> s = planTrajectory(paperInput(*parseProfile("septic")))->sample(rateHz);
        QVERIFY(!s.ok());
        QCOMPARE(s.error().code, ErrorCode::InvalidArgument);
        QVERIFY(s.error().message.find("sample rate is") != std::string::npos);
    }

    void samplesAtListedTimes()
    {
        const Trajectory tr = *planTrajectory(paperInput(*parseProfile("cubic")));
        const std::vector<TimedJointState> s = tr.sampleAt({3.0, 0.0, 9.0});
        QCOMPARE(s.size(), std::size_t(3));
        QCOMPARE(s[0].tS, 3.0);
        QVERIFY(std::abs(s[0].state.v[kPaperJoint] - 25.375) < 1e-9);
        QCOMPARE(s[2].state.q[kPaperJoint], 0.5);
    }

    void shapesHaveNoCoefficients()
    {
        const Result<std::vector<double>> c = planTrajectory(paperInput(*parseProfile("lspb")))->coefficients(0);
        QVERIFY(!c.ok());
        QVERIFY(c.error().message.find("trapezoidal has no polynomial coefficients") != std::string::npos);
        QVERIFY(!planTrajectory(paperInput(*parseProfile("cubic")))->coefficients(5).ok());
    }
};

SPOONBOT_TEST_MAIN_CORE(TestTrajectoryPlanner)
#include "tst_trajectoryplanner.moc"
