#pragma once
// Shortest duration of a polynomial with non-rest boundary conditions. Its peaks are not
// simple powers of 1/T (the boundary rates do not scale), and may even grow again for long
// durations, so the search scans T geometrically upward from kMinPlanDurationS until the
// first duration that respects every limit, then bisects the last bracket.

#include "common/error.h"
#include "trajectory/trajectoryinput.h"

namespace spoonbot {

inline constexpr double kMaxSearchDurationS = 1e4; //!< [s] longest duration tried
inline constexpr double kSearchGrowth = 1.25;      //!< ratio between scanned durations

//! Smallest feasible T [s] to 1e-12 relative, or Infeasible naming the limit that held it.
Result<double> searchMinimumDurationS(const TrajectoryInput &input);

} // namespace spoonbot
