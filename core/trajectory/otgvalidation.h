#pragma once
// The one validation gate of the OTG planner: every field before any math.

#include "common/error.h"
#include "trajectory/otginput.h"

namespace spoonbot {

//! InvalidArgument for a non-finite value or a limit <= 0; JointLimit for a start or goal
//! outside the limits, or a start acceleration that must carry the velocity past its limit
//! even when braked at full jerk. Messages name joint, quantity, value and unit.
VoidResult validateOtgInput(const OtgInput &input);

} // namespace spoonbot
