#include "flash/avrdudeoutput.h"

#include <QRegularExpression>
#include <QStringList>

namespace spoonbot::flash {

namespace {

bool containsAny(const QString &text, std::initializer_list<const char *> needles)
{
    for (const char *needle : needles) {
        if (text.contains(QLatin1String(needle), Qt::CaseInsensitive))
            return true;
    }
    return false;
}

//! avrdude's last non-empty line without its "avrdude: " prefix, for failures it has no words for.
QString lastLine(const QString &stderrText)
{
    const QStringList lines = stderrText.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    for (auto it = lines.crbegin(); it != lines.crend(); ++it) {
        QString line = it->trimmed();
        if (line.isEmpty())
            continue;
        line.remove(QRegularExpression(QStringLiteral("^avrdude:?\\s*")));
        return line;
    }
    return QStringLiteral("(no output)");
}

} // namespace

const char *flashFailureName(FlashFailure failure)
{
    switch (failure) {
    case FlashFailure::None: return "none";
    case FlashFailure::InvalidRequest: return "invalid_request";
    case FlashFailure::ToolMissing: return "tool_missing";
    case FlashFailure::FirmwareMissing: return "firmware_missing";
    case FlashFailure::PortMissing: return "port_missing";
    case FlashFailure::PermissionDenied: return "permission_denied";
    case FlashFailure::PortBusy: return "port_busy";
    case FlashFailure::NoAnswer: return "no_answer";
    case FlashFailure::WrongBoard: return "wrong_board";
    case FlashFailure::VerifyFailed: return "verify_failed";
    case FlashFailure::TimedOut: return "timed_out";
    case FlashFailure::Cancelled: return "cancelled";
    case FlashFailure::Other: return "other";
    }
    return "other";
}

AvrdudeDiagnosis diagnoseAvrdude(int exitCode, const QString &stderrText, const QString &portPath,
                                 const QString &hexPath)
{
    if (exitCode == 0)
        return {};
    const QString &err = stderrText;
    // The port errors come from ser_open() before any talking, so they are checked first.
    if (containsAny(err, {"permission denied"})) {
        return {FlashFailure::PermissionDenied,
                QStringLiteral("permission denied opening %1; install the udev rule (the spoonbot package does) "
                               "and plug the board in again, or join the dialout group: "
                               "sudo adduser $USER dialout, then log out and in")
                    .arg(portPath)};
    }
    if (containsAny(err, {"device or resource busy"})) {
        return {FlashFailure::PortBusy,
                QStringLiteral("%1 is busy: another program has it open; disconnect spoonbot (or the serial "
                               "monitor) from the robot and flash again")
                    .arg(portPath)};
    }
    if (containsAny(err, {"can't open device", "no such file or directory", "no such device"})
        && !containsAny(err, {"input file"})) {
        return {FlashFailure::PortMissing,
                QStringLiteral("cannot open %1: no such device; is the robot plugged in? "
                               "(spoonbot-cli ports lists the ports)")
                    .arg(portPath)};
    }
    const QRegularExpression signature(QStringLiteral("device signature = (0x[0-9a-f]+)"),
                                       QRegularExpression::CaseInsensitiveOption);
    if (containsAny(err, {"invalid device signature", "expected signature"})) {
        const QRegularExpressionMatch match = signature.match(err);
        return {FlashFailure::WrongBoard,
                QStringLiteral("the board on %1 is not an ATmega2560 (device signature %2, expected 0x1e9801); "
                               "spoonbot's firmware runs only on an Arduino Mega 2560")
                    .arg(portPath, match.hasMatch() ? match.captured(1) : QStringLiteral("unknown"))};
    }
    if (containsAny(err, {"not in sync", "getsync", "not responding", "timeout communicating",
                          "receivemessage(): timeout", "failed miserably"})) {
        return {FlashFailure::NoAnswer,
                QStringLiteral("the board on %1 did not answer avrdude (not in sync); check that it is an "
                               "Arduino Mega 2560 with its bootloader, press its reset button and flash again")
                    .arg(portPath)};
    }
    if (containsAny(err, {"verification error", "content mismatch", "verification mismatch"})) {
        return {FlashFailure::VerifyFailed,
                QStringLiteral("the firmware written to %1 read back differently (verification error); "
                               "flash again, and try another USB cable if it repeats")
                    .arg(portPath)};
    }
    if (containsAny(err, {"input file", "invalid record", "error reading"})) {
        return {FlashFailure::FirmwareMissing,
                QStringLiteral("avrdude could not read the firmware file %1: %2").arg(hexPath, lastLine(err))};
    }
    return {FlashFailure::Other,
            QStringLiteral("avrdude failed with exit code %1 on %2: %3").arg(exitCode).arg(portPath, lastLine(err))};
}

} // namespace spoonbot::flash
