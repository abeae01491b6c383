#pragma once
// spoonbot-cli plan --cases FILE.csv: every row of a file in the Ruckig reference format
// planned by the time-optimal planner (no position limits: it tests the planner itself),
// each plan timed in-process.

#include "options.h"

#include <QString>

namespace spoonbot::cli {

//! Prints case,duration_s,plan_ns per row (csv and text; json: spoonbot.plancases/1).
//! A refused row has an empty duration and its reason on stderr; a bad file exits 2.
int runPlanCases(const QString &path, Format format);

} // namespace spoonbot::cli
