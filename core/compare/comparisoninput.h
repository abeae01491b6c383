#pragma once
// What the engineering screen compares: one move (or a path through via poses) planned with
// several profiles. Plain data; ComparisonModel plans it.

#include "common/types.h"
#include "trajectory/boundaryconditions.h"
#include "trajectory/profilespec.h"

#include <optional>
#include <vector>

namespace spoonbot {

struct ComparisonInput
{
    JointVector startDeg = JointVector::Zero(); //!< [deg]
    JointVector goalDeg = JointVector::Zero();  //!< [deg]
    //! [deg] poses passed on the way; empty = one single-segment move.
    std::vector<JointVector> viaDeg;
    //! [s] > 0, the whole move (split equally over the segments of a via path);
    //! empty = the shortest duration the joint limits allow.
    std::optional<double> durationS;
    std::vector<ProfileSpec> profiles;          //!< one curve each
    //! Rates at both ends of a single-segment move; a via path always starts and ends at rest.
    BoundaryConditions boundary;
    //! Via path only: also plan the smooth minimum-jerk spline (the profile-free cycle mode).
    bool includeSmooth = true;
};

//! The paper's Table VII move: joint 5 from -101 deg to 0.5 deg in 6 s, the other joints
//! held at `holdDeg`, compared as parabolic, cubic, septic and nonic.
ComparisonInput tableVIIInput(const JointVector &holdDeg);

} // namespace spoonbot
