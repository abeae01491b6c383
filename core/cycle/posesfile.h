#pragma once
// The poses file: one per user profile, saved by the GUI. Versioned JSON, Qt Core only here.
//
// {
//   "schema_version": 1,
//   "home":  POSE,
//   "bowls": [ { "pose": POSE, "dip_depth_mm": 20, "scoop_length_mm": 15 }, ... ],
//   "mouth": POSE,
//   "parameters": {                      (every key optional; defaults of CycleParameters)
//     "profile": "quintic", "preset": "gentle|normal|fast", "mode": "smooth|stop",
//     "approach_distance_mm": 30, "approach_speed_mm_s": 30, "approach_accel_mm_s2": 60,
//     "dwell_s": 2, "bowl": 0, "max_tilt_deg": 5, "max_spill_angle_deg": 10 }
// }
// POSE is { "joints_deg": [5 numbers] } (taught by jogging) or
//         { "tip_mm": [x, y, z], "pitch_deg": p } (solved by IK); "bowl" is 0-based.
// "note" keys anywhere are free text. See resources/poses/example-poses.json.

#include "common/error.h"
#include "cycle/cycleinput.h"

#include <QByteArray>
#include <QString>

namespace spoonbot {

inline constexpr int kPosesSchemaVersion = 1;
//! Largest poses file accepted [bytes].
inline constexpr qint64 kMaxPosesFileBytes = 1024 * 1024;

struct PosesFile
{
    FeedingPoses poses;
    CycleParameters parameters;
};

//! ConfigInvalid naming the field path, e.g. "bowls[0].dip_depth_mm is missing; must be a number [mm]".
Result<PosesFile> parsePosesFile(const QByteArray &json);
//! Indented JSON in the same schema; parsePosesFile() gives it back.
QByteArray posesFileToJson(const PosesFile &file);
//! Io if unreadable, else as parsePosesFile with "<path>: " before the message. Removes
//! the temps a killed save left.
Result<PosesFile> loadPosesFile(const QString &path);
//! Written atomically (writeFileAtomically): DiskFull or Io, old file kept, on failure.
VoidResult savePosesFile(const PosesFile &file, const QString &path);

} // namespace spoonbot
