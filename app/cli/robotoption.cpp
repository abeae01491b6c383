#include "robotoption.h"

#include "robot/robotconfig.h"

namespace spoonbot::cli {

void addRobotOption(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("robot"),
                      QStringLiteral("Robot file (JSON) instead of the built-in arm."),
                      QStringLiteral("file")});
}

Result<RobotModel> robotFromOptions(const QCommandLineParser &parser)
{
    if (!parser.isSet(QStringLiteral("robot")))
        return defaultRobotModel();
    return loadRobotModel(parser.value(QStringLiteral("robot")));
}

} // namespace spoonbot::cli
