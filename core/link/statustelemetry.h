#pragma once
// A STATUS frame in host units: what the firmware reported, into the link's Telemetry.

#include "link/linktypes.h"
#include "protocol/messages.h"

namespace spoonbot::link {

//! Overwrites the firmware's part of `telemetry` with `status`; its host counters stay.
void applyStatus(const proto::Status &status, Telemetry &telemetry);

} // namespace spoonbot::link
