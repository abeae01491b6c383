#pragma once

//! Prints the single-segment trajectory timings: us per synchronized 5-joint plan for every
//! profile (duration given and from limits) and ns per sampled 5-joint state.
void benchTrajectory();
