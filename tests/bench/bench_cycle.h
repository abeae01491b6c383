#pragma once
// Timings of the feeding cycle planner and of via-point plans; prints to stdout.

void benchCycle();
