#include "ports/portdiscovery.h"

#include <QCoreApplication>
#include <QSerialPortInfo>

#include <algorithm>

namespace spoonbot::ports {

namespace {

struct UsbId
{
    quint16 vendor;
    quint16 product;
};

constexpr UsbId kArduinoIds[] = {
    {0x2341, 0x0010}, {0x2341, 0x0042}, {0x2341, 0x0210}, {0x2341, 0x0242}, // Arduino Mega 2560
    {0x2A03, 0x0010}, {0x2A03, 0x0042},                                     // arduino.org Mega
    {0x1A86, 0x7523},                                                       // CH340 clones
};

PortEntry entryFor(const QSerialPortInfo &info)
{
    PortEntry entry;
    entry.portName = info.portName();
    entry.systemPath = info.systemLocation();
    entry.likelyArduino = info.hasVendorIdentifier() && info.hasProductIdentifier()
                          && isLikelyArduino(info.vendorIdentifier(), info.productIdentifier());
    const QString what = !info.description().isEmpty() ? info.description() : info.manufacturer();
    entry.displayName = what.isEmpty() ? entry.portName : entry.portName + QStringLiteral(" — ") + what;
    return entry;
}

PortEntry simulatedEntry()
{
    PortEntry entry;
    entry.portName = QString::fromLatin1(kSimulatedPortName);
    entry.displayName = simulatedRobotName();
    entry.simulated = true;
    return entry;
}

} // namespace

QString simulatedRobotName()
{
    // Shown on every screen's status bar and in the port list, so in the user's language.
    return QCoreApplication::translate("PortDiscovery", "Simulated robot");
}

bool isSimulatedPort(const QString &portName)
{
    return portName == QLatin1String(kSimulatedPortName);
}

bool isLikelyArduino(quint16 vendorId, quint16 productId)
{
    return std::any_of(std::begin(kArduinoIds), std::end(kArduinoIds),
                       [=](const UsbId &id) { return id.vendor == vendorId && id.product == productId; });
}

QList<PortEntry> discoverPorts()
{
    QList<PortEntry> arduinos;
    QList<PortEntry> others;
    for (const QSerialPortInfo &info : QSerialPortInfo::availablePorts()) {
        const PortEntry entry = entryFor(info);
        (entry.likelyArduino ? arduinos : others).append(entry);
    }
    return arduinos + QList<PortEntry>{simulatedEntry()} + others;
}

QString defaultPortName()
{
    return discoverPorts().first().portName;
}

} // namespace spoonbot::ports
