#pragma once
// Which robots can be connected to: serial ports (Arduino Megas and CH340 clones first,
// recognised by USB vendor/product id) and the simulated robot, the default when no
// Arduino is plugged in. Any other port or pty path may still be typed by hand.

#include <QList>
#include <QString>

namespace spoonbot::ports {

//! Port name that selects the in-process simulated robot.
inline constexpr char kSimulatedPortName[] = "sim";

//! The one display name of the simulated robot, used everywhere.
QString simulatedRobotName();

//! True for "sim" (the simulated robot).
bool isSimulatedPort(const QString &portName);

//! Arduino Mega 2560 (2341:0010/0042/0210/0242, 2A03:0010/0042) or CH340 clone (1a86:7523).
bool isLikelyArduino(quint16 vendorId, quint16 productId);

struct PortEntry
{
    QString portName;     //!< what connect takes: "sim", "ttyACM0" or a path
    QString displayName;  //!< "Simulated robot", or "ttyACM0 — Arduino Mega 2560"
    QString systemPath;   //!< "/dev/ttyACM0"; empty for the simulated robot
    bool likelyArduino = false;
    bool simulated = false;
};

//! Likely Arduinos first, then the simulated robot, then every other serial port.
QList<PortEntry> discoverPorts();

//! The first likely Arduino, or the simulated robot when there is none.
QString defaultPortName();

} // namespace spoonbot::ports
