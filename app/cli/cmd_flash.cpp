// spoonbot-cli flash: write the shipped firmware (or --hex FILE) to the Arduino Mega with
// avrdude, passing its progress through to stderr.

#include "commandlist.h"
#include "options.h"

#include "flash/firmwareflasher.h"

#include <QEventLoop>
#include <QTextStream>

namespace spoonbot::cli {

int runFlash(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Flash spoonbot's firmware to the Arduino Mega 2560 with avrdude (sudo apt install avrdude). "
        "The board restarts with the new firmware when done."));
    parser.addOption({QStringLiteral("port"),
                      QStringLiteral("Serial port of the board, e.g. /dev/ttyACM0 or /dev/spoonbot (required; "
                                     "spoonbot-cli ports lists them)."),
                      QStringLiteral("PATH")});
    parser.addOption({QStringLiteral("hex"),
                      QStringLiteral("Intel HEX file to write (default: the installed %1).")
                          .arg(QLatin1String(flash::kFirmwareFileName)),
                      QStringLiteral("FILE")});
    if (const auto exit = parseArguments(parser, arguments))
        return *exit;
    if (!parser.isSet(QStringLiteral("port")))
        return failInput(QStringLiteral("--port is required (flashing the wrong board overwrites its program); "
                                        "spoonbot-cli ports lists the ports"));
    flash::FlashRequest request;
    request.port = parser.value(QStringLiteral("port"));
    request.hexPath = parser.isSet(QStringLiteral("hex")) ? parser.value(QStringLiteral("hex"))
                                                          : flash::FirmwareFlasher::shippedFirmwarePath();
    if (request.hexPath.isEmpty()) {
        return failInput(QStringLiteral("no installed firmware found (looked for %1); pass --hex FILE")
                             .arg(flash::FirmwareFlasher::firmwareSearchPaths().join(QStringLiteral(", "))));
    }

    flash::FirmwareFlasher flasher;
    QTextStream err(stderr);
    QEventLoop loop;
    VoidResult result = Error{ErrorCode::Io, "avrdude did not report"};
    QObject::connect(&flasher, &flash::FirmwareFlasher::output, [&err](const QString &text) { err << text << Qt::flush; });
    QObject::connect(&flasher, &flash::FirmwareFlasher::finished, [&](const VoidResult &status) {
        result = status;
        loop.quit();
    });
    err << "Flashing " << request.hexPath << " to " << flash::FirmwareFlasher::portPath(request.port) << Qt::endl;
    flasher.start(request);
    if (flasher.isRunning())
        loop.exec();
    if (!result) {
        // A --hex file that is missing or unreadable is bad input, like a bad port name.
        const bool badHex = flasher.lastFailure() == flash::FlashFailure::FirmwareMissing && parser.isSet(QStringLiteral("hex"));
        err << "spoonbot-cli: " << (badHex ? "--hex: " : "") << QString::fromStdString(result.error().message) << Qt::endl;
        return badHex || flasher.lastFailure() == flash::FlashFailure::InvalidRequest ? kExitBadInput : kExitFailure;
    }
    QTextStream(stdout) << "Flashed " << request.hexPath << " to " << flash::FirmwareFlasher::portPath(request.port)
                        << "; the board restarts with the new firmware." << Qt::endl;
    return kExitOk;
}

} // namespace spoonbot::cli
