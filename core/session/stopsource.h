#pragma once
// Who stopped the arm, for the meal log and the caregiver's record of a stop.

#include <QString>

#include <optional>

namespace spoonbot::session {

enum class StopSource {
    StopButton, //!< the STOP bar (touch or mouse)
    EscKey,     //!< Esc, anywhere in the application
    Firmware,   //!< the firmware stopped or faulted on its own
    Program,    //!< a caller without a person behind it (the command line, a test)
};

//! "stop_button", "esc", "firmware", "program": stable names for files.
QString keyOf(StopSource source);
//! The inverse of keyOf(); empty for an unknown key.
std::optional<StopSource> stopSourceFromKey(const QString &key);

} // namespace spoonbot::session
