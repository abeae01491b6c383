#include "sim/transportfactory.h"

#include "ports/portdiscovery.h"
#include "link/serialtransport.h"
#include "sim/simulatedrobot.h"
#include "sim/virtualtransport.h"

namespace spoonbot::sim {

link::TransportFactory defaultTransportFactory(ModelSource model)
{
    auto robot = std::make_shared<std::shared_ptr<SimulatedRobot>>();
    return [model, robot](const QString &portName) -> std::unique_ptr<link::Transport> {
        if (!ports::isSimulatedPort(portName))
            return std::make_unique<link::SerialTransport>(portName);
        if (!*robot) {
            *robot = std::make_shared<SimulatedRobot>(model);
            (*robot)->startRealTime();
        }
        return std::make_unique<VirtualTransport>(*robot);
    };
}

} // namespace spoonbot::sim
