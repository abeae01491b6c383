// spoonbot-bench: prints this machine's figures for the planning core. Times are wall
// clock on whatever else the machine is doing: compare medians, not single runs.

#include "bench_cycle.h"
#include "bench_kinematics.h"
#include "bench_trajectory.h"

#include <cstdio>

int main()
{
    std::printf("spoonbot-bench\n\n");
    benchTrajectory();
    benchKinematics();
    benchCycle();
    return 0;
}
