#include "bench_otg.h"

#include "trajectory/otgcasefile.h"
#include "trajectory/otgplanner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace spoonbot;

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kPasses = 5; //!< timed passes over the file (one plan per case and pass)

volatile double g_sink = 0.0; //!< keeps results alive

double quantile(std::vector<double> sorted, double q)
{
    std::sort(sorted.begin(), sorted.end());
    const std::size_t at = std::min(sorted.size() - 1, static_cast<std::size_t>(q * static_cast<double>(sorted.size())));
    return sorted[at];
}

} // namespace

void benchOtg()
{
    const Result<std::vector<OtgCase>> cases = readOtgCases(SPOONBOT_OTG_REFERENCE_CSV);
    if (!cases) {
        std::printf("otg: %s\n", cases.error().toString().c_str());
        return;
    }
    std::vector<double> restNs, movingNs;
    int refused = 0;
    for (int pass = 0; pass < kPasses; ++pass) {
        for (const OtgCase &c : *cases) {
            const Clock::time_point start = Clock::now();
            const Result<OtgTrajectory> r = planOtg(c.input);
            const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
            if (!r) {
                refused += pass == 0 ? 1 : 0;
                continue;
            }
            g_sink = g_sink + r->durationS();
            (c.kind == "rest" ? restNs : movingNs).push_back(ns);
        }
    }
    std::printf("otg: time-optimal jerk-limited 5-joint plan over %s\n", SPOONBOT_OTG_REFERENCE_CSV);
    std::printf("  %d passes, %d refused cases left out; [us] median / p99 / p99.9 (target 1.2 / - / 20 rest, 2.3 / - / 20 moving)\n",
                kPasses, refused);
    const struct
    {
        const char *name;
        const std::vector<double> &ns;
    } groups[] = {{"rest", restNs}, {"moving+through", movingNs}};
    for (const auto &g : groups) {
        std::printf("  %-15s %8.3f / %8.3f / %8.3f  (%zu plans)\n", g.name, quantile(g.ns, 0.5) * 1e-3, quantile(g.ns, 0.99) * 1e-3,
                    quantile(g.ns, 0.999) * 1e-3, g.ns.size());
    }
}
