#pragma once
// Robot files: the built-in default arm, loading a user file, saving atomically.

#include "common/error.h"
#include "robot/robotjson.h"
#include "robot/robotmodel.h"

#include <QString>

namespace spoonbot {

//! Resource path of the built-in arm (resources/robots/parikh-5dof.json).
inline constexpr char kDefaultRobotResource[] = ":/spoonbot/robots/parikh-5dof.json";

//! Largest robot file accepted [bytes]; a real one is ~4 KiB.
inline constexpr qint64 kMaxRobotFileBytes = 1024 * 1024;

//! The paper's arm, from the compiled-in resource (validated; aborts if the build is broken).
RobotModel defaultRobotModel();

//! Reads, parses and validates a robot file (a path or a ":/" resource). Io if unreadable,
//! ConfigInvalid with "<path>: <field> ..." if bad. Removes temps a killed save left.
Result<RobotModel> loadRobotModel(const QString &path);

//! Validates, then writes atomically (writeFileAtomically): on any failure the old file is untouched.
VoidResult saveRobotModel(const RobotModel &model, const QString &path);

} // namespace spoonbot
