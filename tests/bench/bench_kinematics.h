#pragma once

//! Prints kinematics timings on the paper arm: ns per forward kinematics (tool pose and all
//! link frames) and us per spoon IK solve (median, 99th percentile, worst) over random
//! reachable targets, seeded near the answer and unseeded.
void benchKinematics();
