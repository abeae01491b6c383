#include "bench_kinematics.h"

#include "kinematics/fksolverdh.h"
#include "kinematics/iksolverspoonsearch.h"
#include "robot/robotconfig.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <random>
#include <vector>

using namespace spoonbot;

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kFkBatches = 2000;     //!< timed batches of FK calls
constexpr int kFkPerBatch = 100;     //!< FK calls per batch (keeps clock overhead out)
constexpr int kIkTargets = 10000;    //!< random reachable targets per IK mode
constexpr double kSeedNoiseDeg = 10; //!< [deg] seed offset from the generating pose

volatile double g_sink = 0.0; //!< keeps results alive

std::vector<JointVector> randomPoses(const RobotModel &model, int count, std::mt19937 &rng)
{
    std::vector<JointVector> poses(static_cast<std::size_t>(count));
    for (JointVector &q : poses) {
        for (int i = 0; i < kJointCount; ++i) {
            const JointLimits &l = model.limits[static_cast<std::size_t>(i)];
            q[i] = std::uniform_real_distribution<double>(l.minDeg, l.maxDeg)(rng);
        }
    }
    return poses;
}

double elapsedNs(Clock::time_point start)
{
    return std::chrono::duration<double, std::nano>(Clock::now() - start).count();
}

template <typename F>
double medianNsPerCall(const std::vector<JointVector> &poses, F &&call)
{
    std::vector<double> perCall(kFkBatches);
    for (int b = 0; b < kFkBatches; ++b) {
        const auto start = Clock::now();
        for (int i = 0; i < kFkPerBatch; ++i)
            call(poses[static_cast<std::size_t>((b * kFkPerBatch + i) % static_cast<int>(poses.size()))]);
        perCall[static_cast<std::size_t>(b)] = elapsedNs(start) / kFkPerBatch;
    }
    std::nth_element(perCall.begin(), perCall.begin() + kFkBatches / 2, perCall.end());
    return perCall[kFkBatches / 2];
}

void benchIk(const char *label, const RobotModel &model, bool seeded)
{
    std::mt19937 rng(20261213u);
    std::uniform_real_distribution<double> noise(-kSeedNoiseDeg, kSeedNoiseDeg);
    const FkSolverDh fk(model);
    IkSolverSpoonSearch ik(model);
    const std::vector<JointVector> poses = randomPoses(model, kIkTargets, rng);
    std::vector<double> us;
    us.reserve(poses.size());
    long evaluations = 0;
    int failures = 0;
    double worstResidualMm = 0.0;
    for (const JointVector &q : poses) {
        const SpoonPose pose = fk.jntToSpoon(q);
        const SpoonTarget target{pose.tipMm, pose.pitchDeg};
        std::optional<JointVector> seed;
        if (seeded) {
            JointVector s = q;
            for (int i = 0; i < kJointCount; ++i)
                s[i] += noise(rng);
            seed = s;
        }
        const auto start = Clock::now();
        const Result<JointVector> r = ik.cartToJnt(target, seed);
        us.push_back(elapsedNs(start) / 1000.0);
        if (!r) {
            ++failures;
            continue;
        }
        g_sink = g_sink + (*r)[0];
        evaluations += ik.diagnostics().evaluations;
        worstResidualMm = std::max(worstResidualMm, ik.diagnostics().residualMm);
    }
    std::sort(us.begin(), us.end());
    std::printf("  IK %-28s median %6.2f us  p99 %6.2f us  worst %7.2f us  (%d targets, %.0f chain "
                "evaluations/solve, %d failed, worst residual %.1e mm)\n",
                label, us[us.size() / 2], us[us.size() * 99 / 100], us.back(), kIkTargets,
                static_cast<double>(evaluations) / std::max(1, kIkTargets - failures), failures, worstResidualMm);
}

} // namespace

void benchKinematics()
{
    const RobotModel model = defaultRobotModel();
    const FkSolverDh fk(model);
    std::mt19937 rng(7u);
    const std::vector<JointVector> poses = randomPoses(model, 1000, rng);

    std::printf("kinematics (paper arm)\n");
    const double cartNs = medianNsPerCall(poses, [&](const JointVector &q) {
        g_sink = g_sink + fk.jntToCart(q).translation().x();
    });
    std::printf("  FK jntToCart (tool pose)     median %6.1f ns per call\n", cartNs);
    const double spoonNs = medianNsPerCall(poses, [&](const JointVector &q) {
        g_sink = g_sink + fk.jntToSpoon(q).pitchDeg;
    });
    std::printf("  FK jntToSpoon (frames 0..5 + pitch) median %6.1f ns per call\n", spoonNs);
    benchIk("seeded (+-10 deg from answer)", model, true);
    benchIk("unseeded (mid-range seed)", model, false);
}
