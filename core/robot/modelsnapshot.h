#pragma once
// An immutable robot model shared by everyone who reads it: RobotConfigStore hands out a new
// snapshot on every change and never edits one, so a holder never sees half a change.

#include "robot/robotmodel.h"

#include <functional>
#include <memory>

namespace spoonbot {

using ModelSnapshot = std::shared_ptr<const RobotModel>;
//! The model in force now (e.g. RobotConfigStore::snapshot); called as often as needed.
using ModelSource = std::function<ModelSnapshot()>;

//! A source that always answers `model` (tests, the command-line tool).
inline ModelSource fixedModel(RobotModel model)
{
    auto snapshot = std::make_shared<const RobotModel>(std::move(model));
    return [snapshot] { return snapshot; };
}

} // namespace spoonbot
