#include "bench_cycle.h"

#include "cycle/feedingcycle.h"
#include "cycle/viaplanner.h"
#include "robot/robotconfig.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace spoonbot;

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kCyclePlans = 2000; //!< timed feeding-cycle plans per case
constexpr int kViaPlans = 20000;  //!< timed via plans per case

volatile double g_sink = 0.0; //!< keeps results alive

struct Timing
{
    double medianUs = 0.0;
    double worstUs = 0.0;
};

template <typename F>
Timing timeEach(int count, F &&work)
{
    std::vector<double> us;
    us.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const Clock::time_point start = Clock::now();
        work();
        us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    }
    std::sort(us.begin(), us.end());
    return Timing{us[us.size() / 2], us.back()};
}

JointVector joints(double a, double b, double c, double d, double e)
{
    JointVector q;
    q << a, b, c, d, e;
    return q;
}

//! The poses of resources/poses/example-poses.json.
FeedingPoses examplePoses()
{
    FeedingPoses poses;
    poses.home.jointsDeg = joints(90, 90, 0, 0, -90);
    BowlPose bowl;
    bowl.above.jointsDeg = joints(60, 111.16, -78.689, -5.718, -26.753);
    poses.bowls = {bowl};
    poses.mouth.jointsDeg = joints(120, 103.137, -82.381, -25.84, 5.084);
    return poses;
}

} // namespace

void benchCycle()
{
    const RobotModel model = defaultRobotModel();
    std::printf("feeding cycle (example poses, the whole plan home → mouth → home)\n");
    FeedingCyclePlanner planner(model);
    const FeedingPoses poses = examplePoses();
    for (ViaMode mode : {ViaMode::Smooth, ViaMode::Stop}) {
        CycleParameters p;
        p.mode = mode;
        const Timing t = timeEach(kCyclePlans, [&] {
            const Result<FeedingPlan> plan = planner.plan(poses, p);
            g_sink = g_sink + (plan.ok() ? plan->plan.durationS() : -1.0);
        });
        std::printf("  %-6s quintic: median %8.1f us, worst %8.1f us per plan\n", viaModeName(mode), t.medianUs, t.worstUs);
    }

    std::printf("via points (Table III start, one via, Table III end; times from the limits)\n");
    ViaInput in;
    in.limits = model.limits;
    in.waypointsDeg = {joints(-12.5, 120, 0, 0, -101), joints(30, 100, -30, 10, -60), joints(0, 76, -69, -6, 0)};
    for (ViaMode mode : {ViaMode::Smooth, ViaMode::Stop}) {
        in.mode = mode;
        const Timing t = timeEach(kViaPlans, [&] {
            const Result<JointPlan> plan = planVia(in);
            g_sink = g_sink + (plan.ok() ? plan->durationS() : -1.0);
        });
        std::printf("  %-6s 3 waypoints: median %8.2f us, worst %8.1f us per plan\n", viaModeName(mode), t.medianUs,
                    t.worstUs);
    }
    std::printf("\n");
}
