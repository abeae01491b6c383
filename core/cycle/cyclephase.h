#pragma once
// The phases of one feeding cycle. The plan names its segments after them; the names are
// what telemetry, the CLI and the engineering screen show.

#include <optional>
#include <string>

namespace spoonbot {

enum class CyclePhase { ToHome, ToBowl, Dip, Scoop, Lift, Transit, Approach, Dwell, Retreat, Return };

//! The segment name of `phase`: "to_home", "to_bowl", "dip", ...
const char *phaseName(CyclePhase phase);
//! The phase a segment is named after; none for other names ("segment_2").
std::optional<CyclePhase> cyclePhaseFromName(const std::string &name);

} // namespace spoonbot
