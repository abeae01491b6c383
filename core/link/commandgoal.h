#pragma once
// What a host command asks of the firmware: the state it leads to, and its name in messages.

#include "protocol/protocol.h"

#include <QString>

#include <optional>

namespace spoonbot::link {

//! The firmware state a command leads to (START, PAUSE, RESUME, STOP, CLEAR); empty for
//! others. A NAK that finds the firmware there already (a resent command whose first reply
//! was lost) is a success.
std::optional<proto::State> goalOf(proto::MsgType type);

//! "START", "CONFIG", ... or "frame 0x.." for messages.
QString typeName(proto::MsgType type);

} // namespace spoonbot::link
