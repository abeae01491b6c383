#pragma once
// The byte pipe between the link and a robot: a serial port, the in-process simulated
// robot, or a test's fault injector wrapped around either. Bytes arrive in arbitrary
// chunks; the link reassembles frames.

#include <QByteArray>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>

namespace spoonbot::link {

enum class TransportFailure {
    Missing,    //!< no such port
    Busy,       //!< open elsewhere
    Permission, //!< not allowed to open it
    Lost,       //!< read or write error after opening (unplugged, other end gone)
};

class Transport : public QObject
{
    Q_OBJECT
public:
    using QObject::QObject;

    //! Opens synchronously; on failure fills `failure` and `message` (names the port).
    virtual bool open(TransportFailure &failure, QString &message) = 0;
    //! Closes; no signal is emitted afterwards. Safe to call twice.
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    //! Queues bytes; never blocks.
    virtual void write(const QByteArray &bytes) = 0;

signals:
    void bytesReceived(const QByteArray &bytes);
    //! The open transport broke; emitted once, after which it is closed.
    void lost(const QString &message);
};

//! Makes the transport for a port name ("sim" or a device path).
using TransportFactory = std::function<std::unique_ptr<Transport>(const QString &portName)>;

} // namespace spoonbot::link
