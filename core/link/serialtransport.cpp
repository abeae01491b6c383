#include "link/serialtransport.h"

#include <QFileInfo>

namespace spoonbot::link {

SerialTransport::SerialTransport(const QString &portName, QObject *parent)
    : Transport(parent), m_name(portName)
{
    m_port.setPortName(portName);
    connect(&m_port, &QSerialPort::readyRead, this, [this] { emit bytesReceived(m_port.readAll()); });
    connect(&m_port, &QSerialPort::errorOccurred, this, &SerialTransport::onError);
}

SerialTransport::~SerialTransport()
{
    close();
}

bool SerialTransport::open(TransportFailure &failure, QString &message)
{
    m_port.setBaudRate(kBaudRate);
    m_port.setDataBits(QSerialPort::Data8);
    m_port.setParity(QSerialPort::NoParity);
    m_port.setStopBits(QSerialPort::OneStop);
    m_port.setFlowControl(QSerialPort::NoFlowControl);
    if (m_port.open(QIODevice::ReadWrite)) {
        // Raising DTR resets a Mega into its bootloader, as the protocol expects. A pty has
        // no DTR (UnsupportedOperationError): nothing to report.
        m_port.setDataTerminalReady(true);
        m_port.clearError();
        return true;
    }
    const QString &name = m_name;
    const QFileInfo file(name.startsWith(QLatin1Char('/')) ? name : QStringLiteral("/dev/") + name);
    switch (m_port.error()) {
    case QSerialPort::DeviceNotFoundError:
        failure = TransportFailure::Missing;
        message = QStringLiteral("port %1 does not exist (unplugged, or a typo?)").arg(name);
        break;
    case QSerialPort::PermissionError:
        // Qt reports both EACCES and a port locked by another program as PermissionError.
        if (file.exists() && (!file.isReadable() || !file.isWritable())) {
            failure = TransportFailure::Permission;
            message = QStringLiteral("no permission to open %1: add yourself to the dialout group "
                                     "(sudo usermod -aG dialout $USER, then log in again) or install "
                                     "the udev rule")
                          .arg(name);
        } else {
            failure = TransportFailure::Busy;
            message = QStringLiteral("port %1 is busy: another program (serial monitor, avrdude, a second "
                                     "spoonbot) has it open")
                          .arg(name);
        }
        break;
    default:
        failure = file.exists() ? TransportFailure::Busy : TransportFailure::Missing;
        message = QStringLiteral("cannot open %1: %2").arg(name, m_port.errorString());
        break;
    }
    return false;
}

void SerialTransport::close()
{
    if (m_port.isOpen())
        m_port.close();
}

bool SerialTransport::isOpen() const
{
    return m_port.isOpen();
}

void SerialTransport::write(const QByteArray &bytes)
{
    if (m_port.isOpen())
        m_port.write(bytes);
}

void SerialTransport::onError(QSerialPort::SerialPortError error)
{
    // Qt 6.4 may repeat ReadError with a stale errno when the other end vanishes instead of
    // a single ResourceError: both mean the port is gone. Close once, report once.
    switch (error) {
    case QSerialPort::ReadError:
    case QSerialPort::WriteError:
    case QSerialPort::ResourceError:
        if (m_port.isOpen())
            fail(QStringLiteral("lost port %1: %2").arg(m_name, m_port.errorString()));
        break;
    default:
        break;
    }
}

void SerialTransport::fail(const QString &message)
{
    m_port.close();
    emit lost(message);
}

} // namespace spoonbot::link
