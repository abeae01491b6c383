// spoonbot-cli: the planning core and the robot link for scripts and engineers.

#include "command.h"
#include "options.h"
#include "plotoption.h"

#include <QCoreApplication>
#include <QTextStream>

using namespace spoonbot::cli;

namespace {

void printUsage(QTextStream &out)
{
    out << "Usage: spoonbot-cli <command> [options]   (spoonbot-cli <command> --help)\n\n"
           "Angles in degrees, times in seconds, lengths in millimetres; joint lists are\n"
           "five comma-separated values.\n\nCommands:\n";
    for (const Command &command : commands())
        out << "  " << QString::fromLatin1(command.name).leftJustified(10) << command.summary << '\n';
}

} // namespace

int main(int argc, char *argv[])
{
    const auto app = makeApplication(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("spoonbot-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SPOONBOT_VERSION));

    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    if (arguments.isEmpty() || arguments.first() == QLatin1String("--help")
        || arguments.first() == QLatin1String("-h")) {
        QTextStream out(stdout);
        printUsage(out);
        return arguments.isEmpty() ? kExitBadInput : kExitOk;
    }
    if (arguments.first() == QLatin1String("--version")) {
        QTextStream(stdout) << "spoonbot-cli " << SPOONBOT_VERSION << Qt::endl;
        return kExitOk;
    }
    for (const Command &command : commands()) {
        if (arguments.first() == QLatin1String(command.name))
            return command.run(arguments);
    }
    return failInput(QStringLiteral("unknown command '%1'; see spoonbot-cli --help").arg(arguments.first()));
}
