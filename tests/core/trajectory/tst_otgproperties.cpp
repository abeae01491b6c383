// Seeded random properties of the OTG planner over states anywhere within the limits; the
// count comes from --cases (CI: SPOONBOT_PROPERTY_CASES), the seed from --seed.

#include "common/testmain.h"
#include "otgtestsupport.h"
#include "trajectory/durationset.h"
#include "trajectory/otgplanner.h"

#include <QtTest/QTest>

#include <cmath>
#include <random>

using namespace spoonbot;
using namespace spoonbot::test;

namespace {

constexpr int kSamples = 200;        //!< dense samples per joint and trajectory
constexpr int kScanPoints = 2000;    //!< durations scanned per joint in the dense scan
constexpr double kTolerance = 1e-9;  //!< relative, limits and end state

class Random
{
public:
    explicit Random(std::uint32_t salt) : m_engine(propertySeed() ^ salt) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(m_engine); }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }

private:
    std::mt19937 m_engine;
};

//! Limits, a start anywhere within them (that need not overshoot vMax), a goal with 10 %
//! tiny moves and a goal velocity in half the cases.
OtgJointInput randomJoint(Random &r)
{
    OtgJointInput j;
    j.limits = JerkLimits{r.uniform(20.0, 300.0), r.uniform(50.0, 1000.0), r.uniform(200.0, 10000.0)};
    const double vMax = j.limits.maxVelocityDegS;
    const double aMax = j.limits.maxAccelDegS2;
    const bool moving = r.chance(0.7);
    j.start.positionDeg = r.uniform(-150.0, 150.0);
    do {
        j.start.velocityDegS = moving ? r.uniform(-vMax, vMax) : 0.0;
        j.start.accelDegS2 = moving ? r.uniform(-aMax, aMax) : 0.0;
    } while (std::abs(j.start.velocityDegS + j.start.accelDegS2 * std::abs(j.start.accelDegS2) / (2.0 * j.limits.maxJerkDegS3)) > vMax);
    j.goalDeg = j.start.positionDeg + (r.chance(0.1) ? r.uniform(-1.0, 1.0) : r.uniform(-200.0, 200.0));
    j.goalVelocityDegS = r.chance(0.5) ? r.uniform(-vMax, vMax) : 0.0;
    return j;
}

DurationSet durationsOf(const OtgJointInput &j)
{
    const double v0 = j.start.velocityDegS;
    const double a0 = j.start.accelDegS2;
    return DurationSet(ExtremalPath(j.limits, v0, a0, j.goalVelocityDegS, +1),
                       ExtremalPath(j.limits, v0, a0, j.goalVelocityDegS, -1), j.goalDeg - j.start.positionDeg);
}

QString describe(const OtgJointInput &j)
{
    return QString("limits %1 %2 %3, start %4 %5 %6, goal %7 %8")
        .arg(j.limits.maxVelocityDegS, 0, 'g', 17).arg(j.limits.maxAccelDegS2, 0, 'g', 17).arg(j.limits.maxJerkDegS3, 0, 'g', 17)
        .arg(j.start.positionDeg, 0, 'g', 17).arg(j.start.velocityDegS, 0, 'g', 17).arg(j.start.accelDegS2, 0, 'g', 17)
        .arg(j.goalDeg, 0, 'g', 17).arg(j.goalVelocityDegS, 0, 'g', 17);
}

bool blocks(const DurationSet &s, double t)
{
    return s.earliestFrom(t) > t;
}

} // namespace

class TestOtgProperties : public QObject
{
    Q_OBJECT

private slots:
    void randomStatesHoldLimitsAndLandTogether()
    {
        Random r(1u);
        int blockedCases = 0;
        for (int c = 0; c < propertyCases(); ++c) {
            OtgInput in;
            for (OtgJointInput &j : in.joints)
                j = randomJoint(r);
            const Result<OtgTrajectory> plan = planOtg(in);
            QVERIFY2(plan.ok(), plan.ok() ? "" : plan.error().toString().c_str());
            const OtgCheck check = checkOtg(*plan, in, kSamples);
            QString joints;
            for (const OtgJointInput &j : in.joints)
                joints += "\n  " + describe(j);
            const QByteArray where = "case " + QByteArray::number(c) + " seed " + QByteArray::number(propertySeed()) + joints.toUtf8();
            QVERIFY2(check.limitExcess <= kTolerance, (where + " " + check.worst.c_str()).constData());
            QVERIFY2(check.endError <= kTolerance, (where + " end error " + QByteArray::number(check.endError)).constData());
            QVERIFY2(check.durationError <= kTolerance, where.constData());

            // T is the largest per-joint minimum unless a joint blocks it; then the end of a
            // blocked interval. Every candidate before T is blocked by some joint.
            std::array<DurationSet, kJointCount> sets{durationsOf(in.joints[0]), durationsOf(in.joints[1]),
                                                      durationsOf(in.joints[2]), durationsOf(in.joints[3]),
                                                      durationsOf(in.joints[4])};
            double latestMin = 0.0;
            for (const DurationSet &s : sets)
                latestMin = std::max(latestMin, s.minimumS());
            const double T = plan->durationS();
            const auto blockedByAny = [&](double t) {
                return std::any_of(sets.begin(), sets.end(), [&](const DurationSet &s) { return blocks(s, t); });
            };
            QVERIFY2(!blockedByAny(T), where.constData());
            if (T == latestMin)
                continue;
            ++blockedCases;
            QVERIFY2(blockedByAny(latestMin), where.constData());
            bool atBlockEnd = false;
            for (const DurationSet &s : sets) {
                for (int b = 0; b < s.blockedCount(); ++b) {
                    atBlockEnd = atBlockEnd || s.blockedEndS(b) == T;
                    if (s.blockedEndS(b) >= latestMin && s.blockedEndS(b) < T)
                        QVERIFY2(blockedByAny(s.blockedEndS(b)), where.constData());
                }
            }
            QVERIFY2(atBlockEnd, where.constData());
        }
        qInfo("%d of %d plans were pushed past a blocked interval", blockedCases, propertyCases());
    }

    // The set's ends are the crossings of the least and farthest travel with the distance:
    // a dense scan of that definition agrees with the set away from its ends.
    void durationSetMatchesADenseScan()
    {
        Random r(2u);
        const int cases = std::max(1, propertyCases() / 10);
        for (int c = 0; c < cases; ++c) {
            const OtgJointInput j = randomJoint(r);
            const double v0 = j.start.velocityDegS;
            const double a0 = j.start.accelDegS2;
            const ExtremalPath farthest(j.limits, v0, a0, j.goalVelocityDegS, +1);
            const ExtremalPath least(j.limits, v0, a0, j.goalVelocityDegS, -1);
            const double d = j.goalDeg - j.start.positionDeg;
            const DurationSet set(farthest, least, d);
            const double t0 = farthest.minDurationS();
            const double span = 2.0 * (std::max(farthest.cruiseStart().durationS, least.cruiseStart().durationS) - t0)
                                + 2.0 * std::abs(d) / j.limits.maxVelocityDegS + 1e-3;
            for (int i = 0; i <= kScanPoints; ++i) {
                const double t = t0 + span * i / kScanPoints;
                const double nearEnd = 1e-7 * span;
                bool nearBoundary = std::abs(t - set.minimumS()) < nearEnd;
                for (int b = 0; b < set.blockedCount(); ++b)
                    nearBoundary = nearBoundary || std::abs(t - set.blockedBeginS(b)) < nearEnd || std::abs(t - set.blockedEndS(b)) < nearEnd;
                if (nearBoundary)
                    continue;
                const bool feasible = least.distanceDeg(t) <= d && d <= farthest.distanceDeg(t);
                const bool inSet = t >= set.minimumS() && !blocks(set, t);
                QVERIFY2(feasible == inSet, qPrintable(QString("case %1 seed %2: T = %3 s feasible %4, in set %5; %6")
                                                           .arg(c).arg(propertySeed()).arg(t, 0, 'g', 17).arg(feasible).arg(inSet)
                                                           .arg(describe(j))));
            }
        }
    }

    // Each extremal profile lasts the asked duration, reaches the goal velocity at a = 0,
    // travels what distanceDeg says and holds the limits (the closed-form inversions).
    void extremalProfilesAreConsistent()
    {
        Random r(3u);
        for (int c = 0; c < propertyCases(); ++c) {
            const OtgJointInput j = randomJoint(r);
            const int direction = r.chance(0.5) ? 1 : -1;
            const ExtremalPath path(j.limits, j.start.velocityDegS, j.start.accelDegS2, j.goalVelocityDegS, direction);
            const double T = path.minDurationS() + r.uniform(0.0, 1.5) * (path.cruiseStart().durationS - path.minDurationS() + 0.1);
            const JerkProfile p = path.profile(T);
            const JerkState e = p.end();
            const JerkPeaks peak = p.peaks();
            const QByteArray where = "case " + QByteArray::number(c) + " seed " + QByteArray::number(propertySeed());
            QVERIFY2(std::abs(p.durationS() - T) <= 1e-12 * std::max(1.0, T), where.constData());
            QVERIFY2(std::abs(e.velocityDegS - j.goalVelocityDegS) <= 1e-9 * j.limits.maxVelocityDegS, where.constData());
            QVERIFY2(std::abs(e.accelDegS2) <= 1e-9 * j.limits.maxAccelDegS2, where.constData());
            QVERIFY2(std::abs(e.positionDeg - path.distanceDeg(T)) <= 1e-9 * std::max(1.0, std::abs(e.positionDeg)), where.constData());
            QVERIFY2(peak.velocityDegS <= j.limits.maxVelocityDegS * (1 + kTolerance), where.constData());
            QVERIFY2(peak.accelDegS2 <= j.limits.maxAccelDegS2 * (1 + kTolerance), where.constData());
            QVERIFY2(peak.jerkDegS3 <= j.limits.maxJerkDegS3 * (1 + kTolerance), where.constData());
        }
    }
};

SPOONBOT_TEST_MAIN_CORE(TestOtgProperties)
#include "tst_otgproperties.moc"
