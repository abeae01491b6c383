#pragma once
// The robot file format: versioned JSON ("schema_version": 1). See
// resources/robots/parikh-5dof.json for the default arm; "note" keys are free text.

#include "common/error.h"
#include "robot/robotmodel.h"

#include <QByteArray>

namespace spoonbot {

//! The schema this build reads and writes.
inline constexpr int kRobotSchemaVersion = 1;

//! Parses and validates a robot file. Errors (ConfigInvalid) name the field path, e.g.
//! "joints[2].limits.max_deg is missing; must be a number [deg]".
Result<RobotModel> parseRobotModel(const QByteArray &json);

//! The model as indented JSON in the same schema; parseRobotModel() gives it back exactly.
QByteArray robotModelToJson(const RobotModel &model);

} // namespace spoonbot
