#include "bench_trajectory.h"

#include "trajectory/planner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

using namespace spoonbot;

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kPlans = 20000;        //!< timed plans per profile and mode
constexpr int kBatches = 2000;       //!< timed batches of state evaluations
constexpr int kStatesPerBatch = 100; //!< evaluations per batch (keeps clock overhead out)

volatile double g_sink = 0.0; //!< keeps results alive

TrajectoryInput benchInput(const ProfileSpec &profile, bool givenDuration)
{
    TrajectoryInput in;
    in.startDeg << -12.5, 120.0, 0.5, 0.5, -101.0;
    in.goalDeg << 0.5, 76.0, -69.0, -6.0, 0.5;
    in.profile = profile;
    for (JointLimits &l : in.limits)
        l = JointLimits{-180.0, 180.0, 120.0, 400.0, 2000.0};
    if (givenDuration)
        in.durationS = 6.0;
    return in;
}

struct Timing
{
    double meanNs = 0.0;
    double worstNs = 0.0;
};

template <typename F>
Timing timeEach(int count, int repeat, F &&work)
{
    Timing t;
    double totalNs = 0.0;
    for (int i = 0; i < count; ++i) {
        const Clock::time_point start = Clock::now();
        for (int r = 0; r < repeat; ++r)
            work(i * repeat + r);
        const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count() / repeat;
        totalNs += ns;
        t.worstNs = std::max(t.worstNs, ns);
    }
    t.meanNs = totalNs / count;
    return t;
}

} // namespace

void benchTrajectory()
{
    std::printf("trajectory: synchronized 5-joint plan [us] (mean / worst of %d)\n", kPlans);
    std::printf("  %-10s %22s %22s\n", "profile", "duration given", "duration from limits");
    const char *names[] = {"linear", "parabolic", "cubic", "quintic", "septic", "nonic", "poly:15",
                           "lspb", "cycloidal", "scurve"};
    PolynomialBasis::instance(); // the one-time cache is not part of a plan
    for (const char *name : names) {
        const ProfileSpec profile = *parseProfile(name);
        Timing modes[2];
        for (int mode = 0; mode < 2; ++mode) {
            const TrajectoryInput in = benchInput(profile, mode == 0);
            modes[mode] = timeEach(kPlans, 1, [&](int) {
                const Result<Trajectory> tr = planTrajectory(in);
                g_sink = g_sink + tr->durationS();
            });
        }
        std::printf("  %-10s %10.3f / %9.3f %10.3f / %9.3f\n", name, modes[0].meanNs * 1e-3, modes[0].worstNs * 1e-3,
                    modes[1].meanNs * 1e-3, modes[1].worstNs * 1e-3);
    }

    {
        // Leaves and arrives moving: the bracketing + bisection duration search.
        TrajectoryInput in = benchInput(*parseProfile("quintic"), false);
        in.boundary.v0 << 10.0, -5.0, 0.0, 3.0, 20.0;
        const Timing t = timeEach(20, 1, [&](int) { g_sink = g_sink + planTrajectory(in)->durationS(); });
        std::printf("  %-10s %22s %10.3f / %9.3f  (non-rest, searched)\n", "quintic", "-", t.meanNs * 1e-3,
                    t.worstNs * 1e-3);
    }

    std::printf("trajectory: sampled 5-joint state q,v,a,j [ns] (mean / worst batch of %d)\n", kStatesPerBatch);
    for (const char *name : {"cubic", "septic", "nonic", "poly:15", "lspb", "cycloidal", "scurve"}) {
        const Trajectory tr = *planTrajectory(benchInput(*parseProfile(name), true));
        const double stepS = tr.durationS() / (kBatches * kStatesPerBatch);
        const Timing t = timeEach(kBatches, kStatesPerBatch, [&](int i) {
            const JointState s = tr.at(stepS * i);
            g_sink = g_sink + s.q[0] + s.v[1] + s.a[2] + s.j[3];
        });
        std::printf("  %-10s %10.1f / %9.1f\n", name, t.meanNs, t.worstNs);
    }
}
