#pragma once
// What went wrong in an avrdude run, read from its exit code and stderr, so the user is told
// the cause and the fix instead of avrdude's last line. Pure text analysis: no process here.

#include <QString>

namespace spoonbot::flash {

//! Why flashing the firmware failed; a UI can show the matching help.
enum class FlashFailure {
    None,             //!< flashed and verified
    InvalidRequest,   //!< no port, or the simulated robot (nothing to flash)
    ToolMissing,      //!< avrdude is not installed
    FirmwareMissing,  //!< the .hex file is missing, unreadable or not Intel HEX
    PortMissing,      //!< no such device: the board is unplugged or the path is wrong
    PermissionDenied, //!< the user may not open the port (udev rule, dialout group)
    PortBusy,         //!< another program has the port open
    NoAnswer,         //!< the bootloader did not answer (not in sync, timeout)
    WrongBoard,       //!< the device signature is not the ATmega2560's
    VerifyFailed,     //!< the flash read back differs from the file
    TimedOut,         //!< avrdude ran longer than the flasher allows
    Cancelled,        //!< the user stopped the flash
    Other,            //!< any other avrdude failure
};

//! Stable lowercase name, e.g. "no_answer" (logs, tests, JSON).
const char *flashFailureName(FlashFailure failure);

struct AvrdudeDiagnosis
{
    FlashFailure failure = FlashFailure::None;
    QString message; //!< names the port and says what to do; empty on success
};

//! Reads one finished avrdude run. `portPath` and `hexPath` name the port and file in the
//! message; a zero exit code is success whatever stderr says.
AvrdudeDiagnosis diagnoseAvrdude(int exitCode, const QString &stderrText, const QString &portPath,
                                 const QString &hexPath);

} // namespace spoonbot::flash
