#include "command.h"

#include "commandlist.h"

namespace spoonbot::cli {

const QList<Command> &commands()
{
    static const QList<Command> list = {
        {"fk", "Spoon pose from joint angles", runFk},
        {"ik", "Joint angles for a spoon tip position and pitch", runIk},
        {"plan", "Plan one synchronized move and sample it", runPlan},
        {"coeffs", "Polynomial coefficients of a move, per joint", runCoeffs},
        {"compare", "Compare profiles at 0, T/2, T and their peaks (paper Table VII)", runCompare},
        {"ports", "Serial ports and the simulated robot spoonbot can connect to", runPorts},
        {"run", "Execute one move on the robot or 'sim', with progress; Ctrl-C stops", runRun},
        {"cycle", "Plan the feeding cycle from a poses file, with phases and delivery metrics", runCycle},
        {"via", "Plan a move through waypoints, stopping at each or smooth through", runVia},
        {"flash", "Write the firmware to the Arduino Mega with avrdude", runFlash},
    };
    return list;
}

} // namespace spoonbot::cli
