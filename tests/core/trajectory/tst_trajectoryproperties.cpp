// Seeded random properties; the count comes from --cases, the seed from --seed.

#include "common/testmain.h"
#include "trajectory/metrics.h"
#include "trajectory/planner.h"
#include "trajectorytestsupport.h"

#include <QtTest/QTest>

#include <cmath>
#include <random>

using namespace spoonbot;
using namespace spoonbot::test;

namespace {

constexpr int kDenseSamples = 4000;

class Random
{
public:
    explicit Random(std::uint32_t salt) : m_engine(propertySeed() ^ salt) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(m_engine); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(m_engine); }

private:
    std::mt19937 m_engine;
};

double rateOf(const JointState &s, int joint, int order)
{
    return order == 1 ? s.v[joint] : (order == 2 ? s.a[joint] : s.j[joint]);
}

double limitOf(const JointLimits &l, int order)
{
    return order == 1 ? l.maxVelocityDegS : (order == 2 ? l.maxAccelDegS2 : l.maxJerkDegS3);
}

//! Rates a boundary value of derivative m is drawn from [deg/s^m].
constexpr double kBoundaryScale[] = {0.0, 60.0, 300.0, 2000.0, 10000.0};

void randomBoundary(Random &r, int order, double fractionOfScale, BoundaryConditions &b)
{
    for (int m = 1; m <= kMaxBoundaryDerivative; ++m) {
        JointVector start = JointVector::Zero();
        JointVector end = JointVector::Zero();
        for (int i = 0; i < kJointCount; ++i) {
            const double scale = fractionOfScale * kBoundaryScale[m];
            if (m < startConditionCount(order))
                start[i] = r.uniform(-scale, scale);
            if (m < endConditionCount(order))
                end[i] = r.uniform(-scale, scale);
        }
        (m == 1 ? b.v0 : m == 2 ? b.a0 : m == 3 ? b.j0 : b.s0) = start;
        (m == 1 ? b.vf : m == 2 ? b.af : m == 3 ? b.jf : b.sf) = end;
    }
}

//! d^4 q / dt^4 from the coefficients in t.
double snapAt(const std::vector<double> &c, double tS)
{
    double snap = 0.0;
    for (std::size_t k = 4; k < c.size(); ++k)
        snap += static_cast<double>(k * (k - 1) * (k - 2) * (k - 3)) * c[k] * std::pow(tS, static_cast<double>(k - 4));
    return snap;
}

constexpr double kPositionScaleDeg = 120.0; //!< [deg] positions are drawn from +-this

//! Within 1e-9 of the range the value was drawn from (positions +-120 deg, jerk +-2000 deg/s^3...).
bool close(double value, double expected, double scale)
{
    return std::abs(value - expected) <= 1e-9 * (1.0 + scale);
}

} // namespace

class TestTrajectoryProperties : public QObject
{
    Q_OBJECT

private slots:
    // Any order, any boundary conditions it can take: the ends are met exactly.
    void polynomialsMeetTheirBoundaryConditions()
    {
        Random r(1u);
        for (int c = 0; c < propertyCases(); ++c) {
            TrajectoryInput in;
            in.profile = ProfileSpec{ProfileKind::Polynomial, r.integer(1, kMaxPolynomialOrder)};
            for (JointLimits &l : in.limits)
                l = JointLimits{-180.0, 180.0, 1e9, 1e9, 1e9};
            for (int i = 0; i < kJointCount; ++i) {
                in.startDeg[i] = r.uniform(-kPositionScaleDeg, kPositionScaleDeg);
                in.goalDeg[i] = r.uniform(-kPositionScaleDeg, kPositionScaleDeg);
            }
            randomBoundary(r, in.profile.order, 1.0, in.boundary);
            in.durationS = r.uniform(0.3, 8.0);
            const Result<Trajectory> tr = planTrajectory(in);
            QVERIFY2(tr.ok(), tr.ok() ? "" : tr.error().message.c_str());
            const double T = tr->durationS();
            const JointState s0 = tr->at(0.0);
            const JointState sf = tr->at(T);
            const QByteArray where = QString("case %1, %2, T = %3 s").arg(c).arg(toString(in.profile).c_str()).arg(T).toLatin1();
            for (int i = 0; i < kJointCount; ++i) {
                QVERIFY2(close(s0.q[i], in.startDeg[i], kPositionScaleDeg) && close(sf.q[i], in.goalDeg[i], kPositionScaleDeg),
                         where.constData());
                for (int m = 1; m <= 3; ++m) {
                    if (m < startConditionCount(in.profile.order))
                        QVERIFY2(close(rateOf(s0, i, m), in.boundary.start(m)[i], kBoundaryScale[m]), where.constData());
                    if (m < endConditionCount(in.profile.order))
                        QVERIFY2(close(rateOf(sf, i, m), in.boundary.end(m)[i], kBoundaryScale[m]), where.constData());
                }
                // Snap through the coefficients in t, which double cannot hold exactly beyond
                // the nonic (they cancel at T), so only up to order 9 and to 1e-7.
                const std::vector<double> coeffs = *tr->coefficients(i);
                const auto snapClose = [](double value, double expected) {
                    return std::abs(value - expected) <= 1e-7 * (1.0 + std::abs(expected));
                };
                if (in.profile.order <= 9 && startConditionCount(in.profile.order) > 4)
                    QVERIFY2(snapClose(snapAt(coeffs, 0.0), in.boundary.s0[i]), where.constData());
                if (in.profile.order <= 9 && endConditionCount(in.profile.order) > 4)
                    QVERIFY2(snapClose(snapAt(coeffs, T), in.boundary.sf[i]), where.constData());
            }
            for (double t = 0.0; t <= T; t += T / 97.0) {
                const JointState s = tr->at(t);
                QVERIFY(s.q.allFinite() && s.v.allFinite() && s.a.allFinite() && s.j.allFinite());
            }
        }
    }

    // With no duration given, every profile stays within the limits it can honour, and the
    // slowest joint touches one of them.
    void shortestPlansHoldAndTouchTheirLimits()
    {
        Random r(2u);
        for (int c = 0; c < propertyCases(); ++c) {
            TrajectoryInput in;
            const int pick = r.integer(0, kMaxPolynomialOrder + 2);
            if (pick < kMaxPolynomialOrder)
                in.profile = ProfileSpec{ProfileKind::Polynomial, pick + 1};
            else
                in.profile = ProfileSpec{static_cast<ProfileKind>(pick - kMaxPolynomialOrder + 1), 0};
            for (int i = 0; i < kJointCount; ++i) {
                in.limits[static_cast<std::size_t>(i)] = JointLimits{-180.0, 180.0, r.uniform(20.0, 400.0),
                                                                     r.uniform(50.0, 2000.0), r.uniform(200.0, 20000.0)};
                in.startDeg[i] = r.uniform(-90.0, 90.0);
                in.goalDeg[i] = r.integer(0, 4) == 0 ? in.startDeg[i] : r.uniform(-90.0, 90.0);
            }
            in.goalDeg[0] = in.startDeg[0] + (in.startDeg[0] < 0.0 ? 30.0 : -30.0); // something moves
            // Every fourth polynomial case leaves and arrives moving (the numeric search). Above
            // ~0.3 vMax an order-15 polynomial can overshoot the speed limit at every duration
            // (Infeasible is then the right answer), so boundary speeds stay within 0.2 vMax.
            if (in.profile.kind == ProfileKind::Polynomial && in.profile.order >= 3 && c % 4 == 0) {
                randomBoundary(r, in.profile.order, 0.0, in.boundary);
                for (int i = 0; i < kJointCount; ++i) {
                    in.boundary.v0[i] = r.uniform(-0.2, 0.2) * in.limits[static_cast<std::size_t>(i)].maxVelocityDegS;
                    in.boundary.vf[i] = r.uniform(-0.2, 0.2) * in.limits[static_cast<std::size_t>(i)].maxVelocityDegS;
                }
            }
            const Result<Trajectory> tr = planTrajectory(in);
            const QByteArray where = QString("case %1, %2").arg(c).arg(toString(in.profile).c_str()).toLatin1();
            QVERIFY2(tr.ok(), (where + ": " + (tr.ok() ? "" : tr.error().message.c_str())).constData());
            const int rates = boundedRateCount(in.profile);
            const double T = tr->durationS();
            for (int k = 0; k <= kDenseSamples; ++k) {
                const JointState s = tr->at(T * k / kDenseSamples);
                QVERIFY2(s.q.allFinite() && s.v.allFinite() && s.a.allFinite() && s.j.allFinite(), where.constData());
                for (int i = 0; i < kJointCount; ++i) {
                    for (int m = 1; m <= rates; ++m) {
                        const double limit = limitOf(in.limits[static_cast<std::size_t>(i)], m);
                        QVERIFY2(std::abs(rateOf(s, i, m)) <= limit * (1.0 + 1e-9), where.constData());
                    }
                }
            }
            const TrajectoryMetrics metrics = computeMetrics(*tr);
            double use = 0.0;
            for (int i = 0; i < kJointCount; ++i) {
                const JointMetrics &j = metrics.joints[static_cast<std::size_t>(i)];
                const double peaks[] = {0.0, j.velocity.value, j.acceleration.value, j.jerk.value};
                for (int m = 1; m <= rates; ++m)
                    use = std::max(use, peaks[m] / limitOf(in.limits[static_cast<std::size_t>(i)], m));
            }
            QVERIFY2(use <= 1.0 + 1e-9 && use >= 1.0 - 1e-6, (where + " use " + QByteArray::number(use, 'g', 12)).constData());
        }
    }

    // A longer duration stretches LSPB and S-curve: peaks fall as (Tmin / T)^m, limits hold.
    void stretchedShapesStayWithinLimits()
    {
        Random r(3u);
        for (int c = 0; c < propertyCases(); ++c) {
            TrajectoryInput in;
            in.profile = ProfileSpec{c % 2 == 0 ? ProfileKind::Lspb : ProfileKind::SCurve, 0};
            for (int i = 0; i < kJointCount; ++i) {
                in.limits[static_cast<std::size_t>(i)] = JointLimits{-180.0, 180.0, r.uniform(20.0, 400.0),
                                                                     r.uniform(50.0, 2000.0), r.uniform(200.0, 20000.0)};
                in.goalDeg[i] = r.uniform(-170.0, 170.0);
            }
            const Trajectory shortest = *planTrajectory(in);
            const double stretch = r.uniform(1.0, 3.0);
            in.durationS = shortest.durationS() * stretch;
            const TrajectoryMetrics fast = computeMetrics(shortest);
            const TrajectoryMetrics slow = computeMetrics(*planTrajectory(in));
            const QByteArray where = QString("case %1, %2").arg(c).arg(toString(in.profile).c_str()).toLatin1();
            for (const TrajectoryMetrics *m : {&fast, &slow}) {
                for (const LimitViolation &v : m->violations)
                    QVERIFY2(v.unbounded && v.quantity == Quantity::Jerk, (where + " " + v.toString().c_str()).constData());
            }
            for (int i = 0; i < kJointCount; ++i) {
                const JointMetrics &f = fast.joints[static_cast<std::size_t>(i)];
                const JointMetrics &s = slow.joints[static_cast<std::size_t>(i)];
                QVERIFY2(std::abs(s.velocity.value * stretch - f.velocity.value) <= 1e-9 * (1.0 + f.velocity.value), where.constData());
                QVERIFY2(std::abs(s.acceleration.value * stretch * stretch - f.acceleration.value) <= 1e-9 * (1.0 + f.acceleration.value), where.constData());
            }
        }
    }
};

SPOONBOT_TEST_MAIN_CORE(TestTrajectoryProperties)
#include "tst_trajectoryproperties.moc"
