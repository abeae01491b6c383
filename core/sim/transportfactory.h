#pragma once
// The transport factory the application uses: "sim" is the simulated robot (one per
// factory, so a reconnect finds the arm where it was), anything else a serial port.

#include "link/transport.h"
#include "robot/modelsnapshot.h"

namespace spoonbot::sim {

//! Serial ports by name or path; "sim" → a real-time SimulatedRobot that follows `model`.
link::TransportFactory defaultTransportFactory(ModelSource model);

} // namespace spoonbot::sim
