// spoonbot-cli ports: the robots spoonbot can connect to (likely Arduinos first, and "sim").

#include "commandlist.h"
#include "options.h"

#include "link/portdiscovery.h"

#include <QTextStream>

namespace spoonbot::cli {

int runPorts(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Serial ports and the simulated robot. '*' marks a likely Arduino Mega (by USB id); "
                       "the first line is the default. A pty path can always be given to run --port."));
    if (const auto exit = parseArguments(parser, arguments))
        return *exit;
    QTextStream out(stdout);
    const QList<link::PortEntry> ports = link::discoverPorts();
    const QString defaultPort = ports.first().portName;
    for (const link::PortEntry &port : ports) {
        out << (port.likelyArduino ? "* " : "  ") << port.portName.leftJustified(14) << ' ' << port.displayName;
        if (!port.systemPath.isEmpty() && port.systemPath != port.portName)
            out << " (" << port.systemPath << ')';
        if (port.portName == defaultPort)
            out << "  [default]";
        out << '\n';
    }
    return kExitOk;
}

} // namespace spoonbot::cli
