#pragma once
// Meals as CSV for a spreadsheet: one row per bite, times in ISO 8601 UTC, durations in
// seconds with two decimals, bowls from 1. The columns are mealCsvColumns().

#include "session/mealrecord.h"

#include <QByteArray>
#include <QStringList>

namespace spoonbot::session {

//! The header row, in order.
QStringList mealCsvColumns();

//! The header and a row for every bite of `meals`, in order; lines end in "\r\n" (RFC 4180).
QByteArray mealsToCsv(const std::vector<MealRecord> &meals);

} // namespace spoonbot::session
