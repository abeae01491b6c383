// The plan-limit check of via and cycle plans: a plan whose only fault is one rate of one
// joint is refused for exactly that rate and joint, whichever they are, including jerk (the
// highest rate a smooth profile bounds) and acceleration (the highest LSPB bounds).

#include "common/testmain.h"
#include "cycle/motionpeaks.h"
#include "cycle/planlimits.h"
#include "cycle/viaplanner.h"
#include "robot/robotconfig.h"
#include "trajectory/planner.h"

#include <QtTest/QTest>

#include <cmath>
#include <string>

using namespace spoonbot;

namespace {

//! Joint `joint` alone moves 30 deg in 1 s from the middle of its range; the others hold.
Trajectory singleJointMove(const ProfileSpec &profile, int joint)
{
    TrajectoryInput in;
    in.limits = defaultRobotModel().limits;
    in.profile = profile;
    for (int j = 0; j < kJointCount; ++j) {
        const JointLimits &l = in.limits[static_cast<std::size_t>(j)];
        in.startDeg[j] = 0.5 * (l.minDeg + l.maxDeg) - 15.0;
    }
    in.goalDeg = in.startDeg;
    in.goalDeg[joint] += 30.0;
    in.durationS = 1.0;
    const Result<Trajectory> trajectory = planTrajectory(in);
    if (!trajectory)
        qFatal("%s", trajectory.error().message.c_str());
    return *trajectory;
}

double &limitOf(JointLimits &limits, Quantity quantity)
{
    switch (quantity) {
    case Quantity::Velocity: return limits.maxVelocityDegS;
    case Quantity::Acceleration: return limits.maxAccelDegS2;
    default: return limits.maxJerkDegS3;
    }
}

double peakOf(const MotionPeaks &peaks, int joint, Quantity quantity)
{
    const auto u = static_cast<std::size_t>(joint);
    switch (quantity) {
    case Quantity::Velocity: return peaks.velocity[u].value;
    case Quantity::Acceleration: return peaks.acceleration[u].value;
    default: return peaks.jerk[u].value;
    }
}

//! Rows: every joint, with every rate the profile bounds. Given its time, LSPB takes its blend
//! from the ratio of the limits, so a lower velocity limit alone reshapes it instead of being
//! broken: `viaRows` leaves that row out.
void addRateRows(bool viaRows)
{
    QTest::addColumn<QString>("profile");
    QTest::addColumn<int>("joint");
    QTest::addColumn<int>("quantity");
    const std::pair<const char *, std::vector<Quantity>> cases[] = {
        {"quintic", {Quantity::Velocity, Quantity::Acceleration, Quantity::Jerk}},
        {"lspb", {Quantity::Velocity, Quantity::Acceleration}},
    };
    for (const auto &[profile, quantities] : cases) {
        for (int joint = 0; joint < kJointCount; ++joint) {
            for (Quantity q : quantities) {
                if (viaRows && std::string(profile) == "lspb" && q == Quantity::Velocity)
                    continue;
                QTest::addRow("%s joint %d %s", profile, joint + 1, quantityName(q)) << profile << joint << int(q);
            }
        }
    }
}

} // namespace

class TestPlanLimits : public QObject
{
    Q_OBJECT

private slots:
    void onlyBrokenRateIsFound_data() { addRateRows(false); }
    void onlyBrokenRateIsFound()
    {
        QFETCH(QString, profile);
        QFETCH(int, joint);
        QFETCH(int, quantity);
        const auto which = static_cast<Quantity>(quantity);
        const Trajectory move = singleJointMove(*parseProfile(profile.toStdString()), joint);
        JointPlan plan;
        plan.append("move", move);
        const double peak = peakOf(scanMotionPeaks(SegmentMotion(move)), joint, which);
        QVERIFY(peak > 1.0);

        auto limits = defaultRobotModel().limits;
        QVERIFY(findLimitViolations(plan, limits).empty());
        limitOf(limits[static_cast<std::size_t>(joint)], which) = 0.95 * peak;
        const std::vector<LimitViolation> found = findLimitViolations(plan, limits);
        QCOMPARE(int(found.size()), 1);
        QCOMPARE(found[0].joint, joint);
        QCOMPARE(int(found[0].quantity), quantity);
        QVERIFY(std::abs(found[0].value - peak) <= 1e-9 * peak);
        QCOMPARE(found[0].limit, 0.95 * peak);
        // Just above the peak, nothing is broken.
        limitOf(limits[static_cast<std::size_t>(joint)], which) = 1.001 * peak;
        QVERIFY(findLimitViolations(plan, limits).empty());
    }

    // The via planner's own gate: given times, the limit one rate of one joint breaks.
    void viaRefusesAPlanThatOnlyBreaksOneRate_data() { addRateRows(true); }
    void viaRefusesAPlanThatOnlyBreaksOneRate()
    {
        QFETCH(QString, profile);
        QFETCH(int, joint);
        QFETCH(int, quantity);
        const auto which = static_cast<Quantity>(quantity);
        ViaInput in;
        in.limits = defaultRobotModel().limits;
        in.profile = *parseProfile(profile.toStdString());
        in.mode = profile == "quintic" ? ViaMode::Smooth : ViaMode::Stop;
        const Trajectory move = singleJointMove(in.profile, joint);
        JointVector via = move.at(1.0).q;
        via[joint] -= 10.0;
        in.waypointsDeg = {move.at(0.0).q, move.at(1.0).q, via};
        in.durationsS = {1.0, 1.0};
        const Result<JointPlan> fine = planVia(in);
        QVERIFY2(fine.ok(), fine.error().message.c_str());
        double peak = 0.0;
        for (const PlanSegment &segment : fine->segments())
            peak = std::max(peak, peakOf(scanMotionPeaks(segment.motion), joint, which));

        limitOf(in.limits[static_cast<std::size_t>(joint)], which) = 0.95 * peak;
        const Result<JointPlan> refused = planVia(in);
        QVERIFY(!refused.ok());
        QCOMPARE(refused.error().code, ErrorCode::JointLimit);
        QCOMPARE(refused.error().joint, joint);
        const QString needle = QStringLiteral("%1 of joint %2 is").arg(quantityName(which)).arg(joint + 1);
        QVERIFY2(QString::fromStdString(refused.error().message).contains(needle), refused.error().message.c_str());
    }
};

SPOONBOT_TEST_MAIN_CORE(TestPlanLimits)
#include "tst_planlimits.moc"
