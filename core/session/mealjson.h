#pragma once
// The meal log's file format: JSON lines, one event each, appended as they happen, so a
// kill at any moment loses at most the bite in progress.
//   {"type":"bite","meal":<ms>,"start":<ms>,"bowl":1,"completed":true,
//    "phases_s":{"to_bowl":3.1,...},"pauses":[{"phase":"to_mouth","s":2.0}],
//    "stop":{"phase":"scooping","by":"esc"},"max_imu_tilt_deg":4.2}
//   {"type":"rest","meal":<ms>,"at":<ms>}
//   {"type":"end","meal":<ms>,"end":<ms>}
// <ms> are milliseconds since the epoch (UTC); a meal is named by its start; bowls count
// from 1 as on screen. Lines that do not parse (a torn last line) are skipped and counted.

#include "session/mealrecord.h"

#include <QByteArray>

namespace spoonbot::session {

QByteArray biteLine(qint64 mealStartMs, const BiteRecord &bite);
QByteArray restLine(qint64 mealStartMs, qint64 atMs);
QByteArray endLine(qint64 mealStartMs, qint64 endMs);

struct MealLogContents
{
    std::vector<MealRecord> meals; //!< oldest first
    int skippedLines = 0;          //!< lines that did not parse
};

//! The meals in `bytes` (a whole log file) of `profile`.
MealLogContents parseMealLog(const QByteArray &bytes, const QString &profile);

//! "to_bowl", "scooping", "to_mouth", "waiting", "returning" for ToBowl .. Returning.
QString phaseKey(CaregiverPhase phase);

} // namespace spoonbot::session
