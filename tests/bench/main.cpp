// spoonbot-bench [SECTION...]: prints this machine's figures for the planning core and the 3D
// view; SECTION is trajectory, otg, kinematics, cycle or view3d (all when none is given), so
// that one section can be profiled alone. Times are wall clock on whatever else the machine is doing:
// compare medians, not single runs.

#include "bench_cycle.h"
#include "bench_kinematics.h"
#include "bench_otg.h"
#include "bench_trajectory.h"
#ifdef SPOONBOT_BENCH_GUI
#include "bench_view3d.h"
#endif

#include <cstdio>
#include <cstring>
#include <vector>

namespace {

struct Section
{
    const char *name;
    void (*run)();
};

const std::vector<Section> &sections()
{
    static const std::vector<Section> all{
        {"trajectory", benchTrajectory},
        {"otg", benchOtg},
        {"kinematics", benchKinematics},
        {"cycle", benchCycle},
#ifdef SPOONBOT_BENCH_GUI
        {"view3d", benchView3d},
#endif
    };
    return all;
}

} // namespace

int main(int argc, char **argv)
{
    std::vector<const Section *> chosen;
    for (int i = 1; i < argc; ++i) {
        const Section *found = nullptr;
        for (const Section &s : sections())
            found = std::strcmp(s.name, argv[i]) == 0 ? &s : found;
        if (!found) {
            std::fprintf(stderr, "spoonbot-bench: unknown section '%s'; the sections are:", argv[i]);
            for (const Section &s : sections())
                std::fprintf(stderr, " %s", s.name);
            std::fprintf(stderr, "\n");
            return 2;
        }
        chosen.push_back(found);
    }
    if (chosen.empty()) {
        for (const Section &s : sections())
            chosen.push_back(&s);
    }
    std::printf("spoonbot-bench\n\n");
    for (const Section *s : chosen)
        s->run();
    return 0;
}
