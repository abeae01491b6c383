// spoonbot-cli ports: the robots spoonbot can connect to (likely Arduinos first, and "sim").

#include "commandlist.h"
#include "jsonout.h"
#include "options.h"

#include "ports/portdiscovery.h"

#include <QTextStream>

namespace spoonbot::cli {

int runPorts(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Serial ports and the simulated robot. '*' marks a likely Arduino Mega (by USB id); "
                       "the first line is the default. A pty path can always be given to run --port."));
    Format format = Format::Text;
    if (const auto exit = parseFormatCommand(parser, arguments, format))
        return *exit;
    const QList<ports::PortEntry> ports = ports::discoverPorts();
    const QString defaultPort = ports.first().portName;
    if (format == Format::Json) {
        QJsonArray list;
        for (const ports::PortEntry &port : ports)
            list.append(QJsonObject{{QStringLiteral("port"), port.portName},
                                    {QStringLiteral("name"), port.displayName},
                                    {QStringLiteral("system_path"), port.systemPath},
                                    {QStringLiteral("likely_arduino"), port.likelyArduino},
                                    {QStringLiteral("simulated"), port.simulated},
                                    {QStringLiteral("default"), port.portName == defaultPort}});
        printJson({{QStringLiteral("schema"), QStringLiteral("spoonbot.ports/1")}, {QStringLiteral("ports"), list}});
        return kExitOk;
    }
    QTextStream out(stdout);
    if (format == Format::Csv) {
        out << "port,name,system_path,likely_arduino,simulated,default\n";
        for (const ports::PortEntry &port : ports)
            out << csvText(port.portName) << ',' << csvText(port.displayName) << ',' << csvText(port.systemPath) << ','
                << int(port.likelyArduino) << ',' << int(port.simulated) << ',' << int(port.portName == defaultPort) << '\n';
        return kExitOk;
    }
    for (const ports::PortEntry &port : ports) {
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
