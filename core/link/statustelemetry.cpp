#include "link/statustelemetry.h"

#include "link/fixedpoint.h"

namespace spoonbot::link {

void applyStatus(const proto::Status &status, Telemetry &t)
{
    t.firmwareState = status.state;
    t.fault = status.fault;
    t.configured = status.flags & proto::kFlagConfigured;
    t.imuOk = status.flags & proto::kFlagImuOk;
    t.starved = status.flags & proto::kFlagStarved;
    t.servosPowered = status.flags & proto::kFlagServosPowered;
    t.stopLatched = status.flags & proto::kFlagStopLatched;
    t.stopButton = status.flags & proto::kFlagStopButton;
    for (int j = 0; j < kJointCount; ++j)
        t.commandedDeg[j] = fromCdeg(status.commandedCdeg[j]);
    t.bufferFill = status.bufferFill;
    t.freeSetpoints = status.freeSetpoints;
    t.lastApplied = status.lastApplied;
    for (std::size_t i = 0; i < 3; ++i)
        t.accelMg[i] = status.accelMg[i];
    t.underruns = status.underruns;
    t.clamped = status.clamped;
    t.rateLimited = status.rateLimited;
    t.fwRxCrcErrors = status.rxCrcErrors;
    t.fwRxFramingErrors = status.rxFramingErrors;
    t.fwRxOverlong = status.rxOverlong;
    t.fwRxMessageErrors = status.rxMessageErrors;
    t.fwTxDropped = status.txDropped;
    t.uptimeMs = status.uptimeMs;
}

} // namespace spoonbot::link
