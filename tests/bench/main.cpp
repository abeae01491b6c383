// spoonbot-bench: prints this machine's figures for the planning core and the 3D view. Times are wall
// clock on whatever else the machine is doing: compare medians, not single runs.

#include "bench_cycle.h"
#include "bench_kinematics.h"
#include "bench_trajectory.h"
#ifdef SPOONBOT_BENCH_GUI
#include "bench_view3d.h"
#endif

#include <cstdio>

int main()
{
    std::printf("spoonbot-bench\n\n");
    benchTrajectory();
    benchKinematics();
    benchCycle();
#ifdef SPOONBOT_BENCH_GUI
    benchView3d();
#endif
    return 0;
}
