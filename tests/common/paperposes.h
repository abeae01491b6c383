#pragma once
// The paper's Table III start and goal poses as the 3D-view tests use them: joints 3-5 moved
// 0.5 deg off exact zero, so no link is drawn edge-on.

#include "common/types.h"

namespace spoonbot::test {

inline JointVector tableIIIStart()
{
    JointVector q;
    q << -12.5, 120.0, 0.5, 0.5, -101.0;
    return q;
}

inline JointVector tableIIIGoal()
{
    JointVector q;
    q << 0.5, 76.0, -69.0, -6.0, 0.5;
    return q;
}

} // namespace spoonbot::test
