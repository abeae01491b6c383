#pragma once
// Planner cases in the reference file's CSV format (shared/reference/README.md): '#'
// comment lines, a header, then per row `case,kind` and per joint i = 1..5 the limits
// vmax i, amax i, jmax i, the start q0 i, v0 i, a0 i, the goal qf i, vf i, af i (one
// column block per quantity), then duration_s. Units: deg, deg/s, deg/s^2, deg/s^3, s.

#include "common/error.h"
#include "trajectory/otginput.h"

#include <string>
#include <vector>

namespace spoonbot {

struct OtgCase
{
    std::string id;            //!< the `case` column
    std::string kind;          //!< rest, moving or through
    OtgInput input;
    double goalAccelDegS2[kJointCount]{}; //!< [deg/s^2] the file's af column (the planner's is 0)
    double referenceDurationS = 0.0;      //!< [s] the file's duration_s
};

//! Every row of the file, or Io / InvalidArgument naming the line, the column and the text.
Result<std::vector<OtgCase>> readOtgCases(const std::string &path);

} // namespace spoonbot
