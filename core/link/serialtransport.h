#pragma once
// A real serial port (or an emulator's pty) at the protocol's 115200 8N1.

#include "link/transport.h"

#include <QSerialPort>

namespace spoonbot::link {

inline constexpr qint32 kBaudRate = 115200; //!< [bit/s]

class SerialTransport : public Transport
{
    Q_OBJECT
public:
    explicit SerialTransport(const QString &portName, QObject *parent = nullptr);
    ~SerialTransport() override;

    bool open(TransportFailure &failure, QString &message) override;
    void close() override;
    bool isOpen() const override;
    void write(const QByteArray &bytes) override;

private:
    void onError(QSerialPort::SerialPortError error);
    void fail(const QString &message);

    QSerialPort m_port;
    QString m_name; //!< as the user gave it (QSerialPort drops "/dev/")
};

} // namespace spoonbot::link
