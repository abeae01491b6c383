#include "link/transportfactory.h"

#include "link/portdiscovery.h"
#include "link/serialtransport.h"
#include "link/simulatedrobot.h"
#include "link/virtualtransport.h"

namespace spoonbot::link {

TransportFactory defaultTransportFactory(ModelSource model)
{
    auto robot = std::make_shared<std::shared_ptr<SimulatedRobot>>();
    return [model, robot](const QString &portName) -> std::unique_ptr<Transport> {
        if (!isSimulatedPort(portName))
            return std::make_unique<SerialTransport>(portName);
        if (!*robot) {
            *robot = std::make_shared<SimulatedRobot>(model);
            (*robot)->startRealTime();
        }
        return std::make_unique<VirtualTransport>(*robot);
    };
}

} // namespace spoonbot::link
