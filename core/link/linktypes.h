#pragma once
// The facts the robot link reports: its state, what the firmware said in HELLO, the
// telemetry of each STATUS, the host's own error counters and the errors it surfaces.

#include "common/types.h"
#include "protocol/protocol.h"

#include <QMetaType>
#include <QString>

#include <array>
#include <cstdint>

namespace spoonbot::link {

enum class LinkState {
    Disconnected,
    Connecting,  //!< port open, waiting for HELLO and the CONFIG_ACKs
    Ready,       //!< configured, firmware IDLE, no plan
    Starting,    //!< a plan is being buffered before START
    Running,     //!< the firmware plays the plan
    Paused,
    Stopped,     //!< STOP latched: clearFault() first
    Faulted,     //!< firmware fault latched: clearFault() first
};

//! "disconnected", "connecting", "ready", ... (logs, status lines).
QString stateName(LinkState state);

enum class LinkErrorKind {
    PortMissing,      //!< no such port (unplugged, typo)
    PortBusy,         //!< another program has the port open
    PermissionDenied, //!< the user may not open the port (dialout group, udev rule)
    NoFirmware,       //!< no HELLO in time: wrong or no spoonbot firmware
    VersionMismatch,  //!< HELLO's protocol version or joint count differ from the host's
    ConfigRejected,   //!< the firmware NAKed a CONFIG, or the model does not fit the wire
    PlanRejected,     //!< a plan violates the limits or the link is not ready for it
    CommandRejected,  //!< the firmware NAKed a command
    FirmwareFault,    //!< the firmware latched a fault (e.g. host silence)
    FirmwareSilent,   //!< no valid frame from the firmware for kFirmwareSilenceMs
    FirmwareRestarted,//!< an unsolicited HELLO while connected (watchdog or brown-out)
    PortLost,         //!< read/write error: unplugged or the other end vanished
};

struct LinkError
{
    LinkErrorKind kind = LinkErrorKind::PortLost;
    QString message; //!< names the port, the quantity, the value and the unit
};

//! What HELLO told the host, plus where it came from.
struct LinkInfo
{
    QString portName;          //!< "sim" or a device path
    QString displayName;       //!< "Simulated robot" or the device path
    QString firmwareVersion;   //!< "major.minor.patch"
    int bufferSetpoints = 0;   //!< [setpoints] firmware ring capacity
    int bufferBytes = 0;       //!< [bytes] receive window
    int servoPeriodMs = 0;     //!< [ms]
    int hostTimeoutMs = 0;     //!< [ms]
    int maxSetpointsPerFrame = 0;
};

//! Errors the host itself counted since connecting.
struct LinkCounters
{
    int naks = 0;              //!< NAK replies received
    int replyTimeouts = 0;     //!< frames with no reply within kReplyTimeoutMs
    int resentSetpoints = 0;   //!< setpoints sent again after a NAK or a lost reply
    int rxCrcErrors = 0;       //!< firmware frames with a bad CRC
    int rxFramingErrors = 0;   //!< firmware frames with bad COBS/escape, short or overlong
    int rxMessageErrors = 0;   //!< firmware frames of unknown type or wrong length
    int planUnderruns = 0;     //!< STATUS reports of starvation before the plan's end
};

//! What one executed plan came to, reported with finished().
struct PlanSummary
{
    double durationS = 0.0;        //!< [s] plan duration
    int setpoints = 0;             //!< setpoints streamed
    double maxTrackingErrorDeg = 0.0; //!< [deg] largest |commanded - plan| seen in STATUS
    int planUnderruns = 0;         //!< starvation before the plan's end
    int naks = 0;
    int replyTimeouts = 0;
    int resentSetpoints = 0;
    int crcErrors = 0;             //!< both directions
};

//! One STATUS from the firmware, in host units, plus the host's counters.
struct Telemetry
{
    proto::State firmwareState = proto::State::Idle;
    proto::Code fault = proto::Code::Ok;
    bool configured = false;
    bool imuOk = false;
    bool starved = false;
    bool servosPowered = false;
    bool stopLatched = false;
    bool stopButton = false;   //!< the STOP button on the robot is pressed (or its wire cut)
    JointVector commandedDeg = JointVector::Zero(); //!< [deg] after the firmware's limits
    int bufferFill = 0;        //!< [setpoints]
    int freeSetpoints = 0;     //!< [setpoints]
    std::uint16_t lastApplied = 0; //!< sequence number of the last setpoint played
    std::array<int, 3> accelMg{};  //!< [mg] sensor frame, zero without IMU
    int underruns = 0;         //!< firmware count of entries into starvation
    int clamped = 0;           //!< setpoints the firmware clamped to angle limits
    int rateLimited = 0;       //!< ticks where the firmware's velocity limit cut a step
    int fwRxCrcErrors = 0;     //!< host frames the firmware rejected for CRC
    int fwRxFramingErrors = 0;
    int fwRxOverlong = 0;
    int fwRxMessageErrors = 0;
    int fwTxDropped = 0;       //!< firmware frames that did not fit its transmit buffer
    std::uint32_t uptimeMs = 0; //!< [ms] firmware time since power-up
    LinkCounters host;
};

} // namespace spoonbot::link

Q_DECLARE_METATYPE(spoonbot::link::LinkError)
Q_DECLARE_METATYPE(spoonbot::link::LinkInfo)
Q_DECLARE_METATYPE(spoonbot::link::Telemetry)
Q_DECLARE_METATYPE(spoonbot::link::PlanSummary)
