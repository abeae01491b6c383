// Multi-segment plans through waypoints: the smooth (minimum-jerk spline) and stop modes,
// timing from the limits, and the refusal of any plan that leaves a joint limit.

#include "common/testmain.h"
#include "cycle/motionpeaks.h"
#include "cycle/planlimits.h"
#include "cycle/viaplanner.h"
#include "robot/robotconfig.h"

#include <QtTest/QTest>

#include <cmath>
#include <random>

using namespace spoonbot;

namespace {

JointVector joints(double a, double b, double c, double d, double e)
{
    JointVector q;
    q << a, b, c, d, e;
    return q;
}

ViaInput paperWaypoints(ViaMode mode)
{
    ViaInput in;
    in.limits = defaultRobotModel().limits;
    in.mode = mode;
    in.profile = *parseProfile("quintic");
    // Table III's initial and final angles with a via point between them.
    in.waypointsDeg = {joints(-12.5, 120, 0, 0, -101), joints(30, 100, -30, 10, -60), joints(0, 76, -69, -6, 0)};
    return in;
}

double largestJump(const JointState &a, const JointState &b, int order)
{
    return order == 1 ? (a.v - b.v).cwiseAbs().maxCoeff() : (a.a - b.a).cwiseAbs().maxCoeff();
}

//! Independent dense check: every 1 ms of the plan within the limits (plus rounding), jerk
//! too where the segment's profile keeps it finite.
void expectWithinLimits(const JointPlan &plan, const std::array<JointLimits, kJointCount> &limits)
{
    const double stepS = 1e-3;
    for (double t = 0.0; t <= plan.durationS(); t += stepS) {
        const JointState s = plan.at(t);
        const bool jerkBounded = boundedRates(plan.segments()[std::size_t(plan.segmentIndexAt(t))].motion) == 3;
        for (int j = 0; j < kJointCount; ++j) {
            const JointLimits &l = limits[static_cast<std::size_t>(j)];
            QVERIFY2(s.q[j] >= l.minDeg - 1e-9 && s.q[j] <= l.maxDeg + 1e-9, qPrintable(QString("joint %1 q %2 at %3").arg(j + 1).arg(s.q[j]).arg(t)));
            QVERIFY(std::abs(s.v[j]) <= l.maxVelocityDegS * (1 + 1e-6));
            QVERIFY(std::abs(s.a[j]) <= l.maxAccelDegS2 * (1 + 1e-6));
            QVERIFY(!jerkBounded || std::abs(s.j[j]) <= l.maxJerkDegS3 * (1 + 1e-6));
        }
    }
}

} // namespace

class TestViaPlanner : public QObject
{
    Q_OBJECT

private slots:
    void smoothIsContinuousAndPassesEveryWaypoint_data()
    {
        QTest::addColumn<bool>("givenTimes");
        QTest::newRow("times from limits") << false;
        QTest::newRow("given times") << true;
    }
    void smoothIsContinuousAndPassesEveryWaypoint()
    {
        QFETCH(bool, givenTimes);
        ViaInput in = paperWaypoints(ViaMode::Smooth);
        in.waypointsDeg.insert(in.waypointsDeg.begin() + 2, joints(10, 90, -50, 0, -20));
        if (givenTimes)
            in.durationsS = {1.0, 0.7, 1.3};
        const Result<JointPlan> plan = planVia(in);
        QVERIFY2(plan.ok(), plan.error().message.c_str());
        const auto &segments = plan->segments();
        QCOMPARE(segments.size(), std::size_t(3));
        if (givenTimes)
            QCOMPARE(plan->durationS(), 3.0);
        for (std::size_t k = 0; k < segments.size(); ++k) {
            const JointState start = motionAt(segments[k].motion, 0.0);
            const JointState end = motionAt(segments[k].motion, segments[k].durationS);
            QVERIFY((start.q - in.waypointsDeg[k]).cwiseAbs().maxCoeff() < 1e-12);
            QVERIFY((end.q - in.waypointsDeg[k + 1]).cwiseAbs().maxCoeff() < 1e-12);
            if (k + 1 < segments.size()) {
                const JointState next = motionAt(segments[k + 1].motion, 0.0);
                QVERIFY(largestJump(end, next, 1) < 1e-6);
                QVERIFY(largestJump(end, next, 2) < 1e-6);
                // The minimum-jerk spline is C4: jerk is continuous too.
                QVERIFY((end.j - next.j).cwiseAbs().maxCoeff() < 1e-6 * (1 + end.j.cwiseAbs().maxCoeff()));
                // It passes through, it does not stop.
                QVERIFY(end.v.cwiseAbs().maxCoeff() > 1.0);
            }
        }
        const JointState first = plan->at(0.0);
        const JointState last = plan->at(plan->durationS());
        QVERIFY(first.v.isZero(1e-12) && first.a.isZero(1e-12));
        QVERIFY(last.v.isZero(1e-9) && last.a.isZero(1e-9));
    }

    // From the limits: the most loaded joint touches one of its limits, none is exceeded.
    void smoothTimingTouchesTheTightestLimit()
    {
        const ViaInput in = paperWaypoints(ViaMode::Smooth);
        const Result<JointPlan> plan = planVia(in);
        QVERIFY(plan.ok());
        double load = 0.0;
        for (const PlanSegment &s : plan->segments()) {
            const MotionPeaks p = scanMotionPeaks(s.motion);
            for (std::size_t j = 0; j < kJointCount; ++j) {
                load = std::max({load, p.velocity[j].value / in.limits[j].maxVelocityDegS,
                                 std::sqrt(p.acceleration[j].value / in.limits[j].maxAccelDegS2),
                                 std::cbrt(p.jerk[j].value / in.limits[j].maxJerkDegS3)});
            }
        }
        QVERIFY(load <= 1.0);
        QVERIFY(load > 1.0 - 1e-5);
        expectWithinLimits(*plan, in.limits);
    }

    // Smooth through beats stopping: the same waypoints take less time.
    void smoothIsFasterThanStop()
    {
        const Result<JointPlan> smooth = planVia(paperWaypoints(ViaMode::Smooth));
        const Result<JointPlan> stop = planVia(paperWaypoints(ViaMode::Stop));
        QVERIFY(smooth.ok() && stop.ok());
        QVERIFY(smooth->durationS() < stop->durationS());
    }

    void stopRestsAtEveryWaypoint_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::newRow("quintic") << "quintic";
        QTest::newRow("septic") << "septic";
        QTest::newRow("lspb") << "lspb";
        QTest::newRow("scurve") << "scurve";
        QTest::newRow("cycloidal") << "cycloidal";
    }
    void stopRestsAtEveryWaypoint()
    {
        QFETCH(QString, profile);
        ViaInput in = paperWaypoints(ViaMode::Stop);
        in.profile = *parseProfile(profile.toStdString());
        const Result<JointPlan> plan = planVia(in);
        QVERIFY2(plan.ok(), plan.error().message.c_str());
        double t = 0.0;
        for (std::size_t k = 0; k < in.waypointsDeg.size(); ++k) {
            const JointState s = plan->at(t);
            QVERIFY((s.q - in.waypointsDeg[k]).cwiseAbs().maxCoeff() < 1e-9);
            QVERIFY(s.v.isZero(1e-9));
            if (k + 1 < in.waypointsDeg.size())
                t += plan->segments()[k].durationS;
        }
        expectWithinLimits(*plan, in.limits);
    }

    void stopPeaksMatchTheTrajectoryMetrics_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::newRow("cubic") << "cubic";
        QTest::newRow("quintic") << "quintic";
        QTest::newRow("nonic") << "nonic";
        QTest::newRow("poly:6") << "poly:6";
    }
    void stopPeaksMatchTheTrajectoryMetrics()
    {
        // The stop-mode peaks scale one joint's exact peaks to the others; computeMetrics finds
        // every joint's own roots, independently.
        QFETCH(QString, profile);
        ViaInput in = paperWaypoints(ViaMode::Stop);
        in.profile = *parseProfile(profile.toStdString());
        const Result<JointPlan> plan = planVia(in);
        QVERIFY2(plan.ok(), plan.error().message.c_str());
        for (const PlanSegment &segment : plan->segments()) {
            const MotionPeaks p = scanMotionPeaks(segment.motion);
            const TrajectoryMetrics m = computeMetrics(std::get<Trajectory>(segment.motion));
            for (int j = 0; j < kJointCount; ++j) {
                const auto u = static_cast<std::size_t>(j);
                const JointMetrics &jm = m.joints[u];
                const std::array<std::pair<double, double>, 5> pairs{{{p.highest[u].value, jm.highestPosition.value},
                                                                      {p.lowest[u].value, jm.lowestPosition.value},
                                                                      {p.velocity[u].value, jm.velocity.value},
                                                                      {p.acceleration[u].value, jm.acceleration.value},
                                                                      {p.jerk[u].value, jm.jerk.value}}};
                for (const auto &[scaled, own] : pairs)
                    QVERIFY2(std::abs(scaled - own) <= 1e-9 * (1.0 + std::abs(own)), qPrintable(QString("joint %1: %2 vs %3").arg(j + 1).arg(scaled).arg(own)));
                QVERIFY(std::abs(p.velocity[u].tS - jm.velocity.tS) < 1e-9 || jm.velocity.value < 1e-12);
            }
        }
    }

    void stretchedPeaksAreThePeaksOfTheStretchedPiece()
    {
        // planVia checks a smooth plan from the timing's peaks scaled, not scanned again.
        ViaInput in = paperWaypoints(ViaMode::Smooth);
        in.durationsS = {1.3, 2.1};
        const Result<JointPlan> plan = planVia(in);
        QVERIFY2(plan.ok(), plan.error().message.c_str());
        for (const PlanSegment &segment : plan->segments()) {
            const QuinticPiece &piece = std::get<QuinticPiece>(segment.motion);
            for (double k : {0.5, 1.7, 3.0}) {
                const MotionPeaks scaled = stretchedPeaks(scanMotionPeaks(SegmentMotion(piece)), k);
                const MotionPeaks scanned = scanMotionPeaks(SegmentMotion(piece.stretched(k)));
                for (std::size_t j = 0; j < kJointCount; ++j) {
                    const std::array<std::pair<Peak, Peak>, 5> pairs{{{scaled.highest[j], scanned.highest[j]},
                                                                      {scaled.lowest[j], scanned.lowest[j]},
                                                                      {scaled.velocity[j], scanned.velocity[j]},
                                                                      {scaled.acceleration[j], scanned.acceleration[j]},
                                                                      {scaled.jerk[j], scanned.jerk[j]}}};
                    for (const auto &[a, b] : pairs) {
                        QVERIFY(std::abs(a.value - b.value) <= 1e-9 * (1.0 + std::abs(b.value)));
                        QVERIFY(std::abs(a.tS - b.tS) <= 1e-9 * (1.0 + b.tS));
                    }
                }
            }
        }
    }

    void phasesNameTheSegments()
    {
        ViaInput in = paperWaypoints(ViaMode::Smooth);
        in.durationsS = {2.0, 3.0};
        const Result<JointPlan> plan = planVia(in);
        QVERIFY(plan.ok());
        QCOMPARE(plan->phaseAt(0.0), std::string("segment_1"));
        QCOMPARE(plan->phaseAt(1.99), std::string("segment_1"));
        QCOMPARE(plan->phaseAt(2.0), std::string("segment_2"));
        QCOMPARE(plan->phaseAt(99.0), std::string("segment_2"));
        QCOMPARE(plan->phases().size(), std::size_t(2));
        QCOMPARE(plan->phases()[1].durationS, 3.0);
    }

    void badInputIsRefusedWithTheReason_data()
    {
        QTest::addColumn<int>("mode");
        QTest::addColumn<QString>("profile");
        QTest::addColumn<QList<double>>("times");
        QTest::addColumn<double>("joint3Via");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("needle");
        const int smooth = static_cast<int>(ViaMode::Smooth);
        const int stop = static_cast<int>(ViaMode::Stop);
        QTest::newRow("too fast") << smooth << "quintic" << QList<double>{0.1, 0.1} << -30.0
                                  << int(ErrorCode::JointLimit) << "velocity of joint";
        QTest::newRow("stop too fast") << stop << "quintic" << QList<double>{0.1, 0.1} << -30.0
                                       << int(ErrorCode::JointLimit) << "phase segment_1: velocity of joint 1";
        QTest::newRow("time count") << smooth << "quintic" << QList<double>{1.0} << -30.0
                                    << int(ErrorCode::InvalidArgument) << "times: 1 given for 2 segments";
        QTest::newRow("negative time") << smooth << "quintic" << QList<double>{1.0, -1.0} << -30.0
                                       << int(ErrorCode::InvalidArgument) << "time of segment 2 is -1 s";
        QTest::newRow("waypoint outside") << smooth << "quintic" << QList<double>{} << -95.0
                                          << int(ErrorCode::JointLimit) << "waypoint 2 joint 3 is -95 deg";
        QTest::newRow("parabolic stop") << stop << "parabolic" << QList<double>{} << -30.0
                                        << int(ErrorCode::Infeasible) << "does not start and end at rest";
    }
    void badInputIsRefusedWithTheReason()
    {
        QFETCH(int, mode);
        QFETCH(QString, profile);
        QFETCH(QList<double>, times);
        QFETCH(double, joint3Via);
        QFETCH(int, code);
        QFETCH(QString, needle);
        ViaInput in = paperWaypoints(static_cast<ViaMode>(mode));
        in.profile = *parseProfile(profile.toStdString());
        in.waypointsDeg[1][2] = joint3Via;
        in.durationsS.assign(times.begin(), times.end());
        const Result<JointPlan> plan = planVia(in);
        QVERIFY(!plan.ok());
        QCOMPARE(int(plan.error().code), code);
        QVERIFY2(QString::fromStdString(plan.error().message).contains(needle), plan.error().message.c_str());
    }

    // Joint 3 runs 0 -> -88 -> -69 deg in 1 s + 1 s: slow enough for every rate limit, but the
    // spline swings to -93.9 deg, past the -90 deg limit, between the waypoints.
    void smoothOvershootIsRefused()
    {
        ViaInput in;
        in.limits = defaultRobotModel().limits;
        in.waypointsDeg = {joints(0, 0, 0, 0, 0), joints(0, 0, -88, 0, 0), joints(0, 0, -69, 0, 0)};
        in.durationsS = {1.0, 1.0};
        const Result<JointPlan> plan = planVia(in);
        QVERIFY(!plan.ok());
        QCOMPARE(plan.error().code, ErrorCode::JointLimit);
        QCOMPARE(plan.error().joint, 2);
        const QString message = QString::fromStdString(plan.error().message);
        QVERIFY2(message.startsWith("phase segment_2: position of joint 3 is -93.876 deg at t = 1.18"), qPrintable(message));
        QVERIFY(message.contains("limit is -90 deg; the path overshoots"));
        in.mode = ViaMode::Stop;
        QVERIFY(planVia(in).ok());
    }

    // Random waypoints and times: a plan is either refused, or within every limit everywhere.
    void randomPlansNeverViolateLimitsSilently()
    {
        std::mt19937 rng(spoonbot::test::propertySeed());
        const auto limits = defaultRobotModel().limits;
        int accepted = 0;
        int refused = 0;
        for (int c = 0; c < spoonbot::test::propertyCases(); ++c) {
            ViaInput in;
            in.limits = limits;
            in.mode = rng() % 2 ? ViaMode::Smooth : ViaMode::Stop;
            const int count = 2 + static_cast<int>(rng() % 5);
            for (int w = 0; w < count; ++w) {
                JointVector q;
                for (int j = 0; j < kJointCount; ++j) {
                    std::uniform_real_distribution<double> d(limits[std::size_t(j)].minDeg, limits[std::size_t(j)].maxDeg);
                    q[j] = d(rng);
                }
                in.waypointsDeg.push_back(q);
            }
            if (rng() % 2) {
                std::uniform_real_distribution<double> d(0.05, 2.0);
                for (int k = 0; k + 1 < count; ++k)
                    in.durationsS.push_back(d(rng));
            }
            const Result<JointPlan> plan = planVia(in);
            if (!plan.ok()) {
                QVERIFY(plan.error().code == ErrorCode::JointLimit);
                QVERIFY(!plan.error().message.empty());
                ++refused;
                continue;
            }
            ++accepted;
            expectWithinLimits(*plan, limits);
            if (QTest::currentTestFailed())
                return;
        }
        QVERIFY(accepted > 0);
        if (spoonbot::test::propertyCases() >= 50)
            QVERIFY(refused > 0);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestViaPlanner)
#include "tst_viaplanner.moc"
