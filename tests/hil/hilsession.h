#pragma once
// One emulated Arduino Mega for a hardware-in-the-loop test: starts spoonbot-sim on the
// real firmware .elf, opens its pty with QSerialPort, speaks the protocol with the host
// codec, and collects the harness's report (servo pulses and host bytes, in emulated
// time). Each session has its own pty symlink, so suites may run side by side.

#include "pulselog.h"

#include "protocol/framedecoder.h"
#include "protocol/frameencoder.h"
#include "protocol/messages.h"

#include <QByteArray>
#include <QList>
#include <QObject>
#include <QProcess>
#include <QSerialPort>
#include <QTemporaryDir>
#include <QTimer>

#include <array>
#include <functional>
#include <optional>

namespace spoonbot::test {

using SetpointCdeg = std::array<int16_t, proto::kJointCount>; //!< [0.01 deg] per joint

//! "pwm" line of the harness: from the frame starting at tUs, `joint` pulses pulseUs.
struct PwmEvent
{
    double tUs = 0.0;     //!< [us] emulated time
    int joint = 0;
    double pulseUs = 0.0; //!< [us], 0 = no pulse
};

struct RxFrame
{
    uint8_t type = 0;
    uint8_t seq = 0;
    QByteArray body;
};

//! The typed message in `frame`, or nullopt if it is another type or malformed.
template <typename Message>
std::optional<Message> unpackFrame(const RxFrame &frame)
{
    Message message;
    if (frame.type != static_cast<uint8_t>(Message::kType)
        || !message.unpack(reinterpret_cast<const uint8_t *>(frame.body.constData()),
                           static_cast<uint8_t>(frame.body.size())))
        return std::nullopt;
    return message;
}

class HilSession : public QObject
{
    Q_OBJECT
public:
    //! Wall-time limit of every wait [ms]. Generous on purpose: on a loaded machine the
    //! emulation runs slower than real time; every assertion is in emulated time.
    static constexpr int kWaitMs = 60000;

    ~HilSession() override;

    //! Extra arguments for spoonbot-sim (e.g. "--imu", "absent"); before start().
    void setHarnessArguments(const QStringList &arguments) { m_harnessArguments = arguments; }
    //! Before start(): has the harness log every single pulse (pulses()).
    void logEveryPulse() { m_logPulses = true; }
    //! Bytes per second of the emulated UART: UBRR 16 with U2X gives 117647 baud, 10 bits
    //! per byte; one byte takes kUartByteUs [us].
    static constexpr double kUartByteUs = 10.0 * 1e6 / 117647.0;

    //! Starts the harness, opens the port and does the HELLO handshake; on failure
    //! returns false with the reason in `why`.
    bool start(QString *why);

    //! HELLO received in start().
    const proto::Hello &hello() const { return m_hello; }

    //! Sends a typed message / an empty command / raw wire bytes; returns the seq used.
    template <typename Message>
    uint8_t send(const Message &message)
    {
        uint8_t wire[proto::kMaxWireFrameBytes];
        const uint8_t seq = nextSeq();
        writeWire(QByteArray(reinterpret_cast<const char *>(wire),
                             proto::encodeMessage(message, seq, wire, sizeof wire)));
        return seq;
    }
    uint8_t sendCommand(proto::MsgType type);
    void sendRaw(const QByteArray &wire);

    //! The reply (HELLO/ACK/NAK/CONFIG_ACK) to host frame `seq`, or nullopt after timeout.
    std::optional<RxFrame> waitReply(uint8_t seq, int timeoutMs = kWaitMs);
    //! The next anonymous NAK (rejectedType 0) after frame index `from`.
    std::optional<proto::Nak> waitAnonymousNak(int from, int timeoutMs = kWaitMs);
    //! First STATUS after frame index `from` for which `accept` holds.
    std::optional<proto::Status> waitStatus(int from,
                                            const std::function<bool(const proto::Status &)> &accept,
                                            int timeoutMs = kWaitMs);
    //! Waits until the emulated clock passes `tUs` [us]; false after kWaitMs of wall time.
    bool waitUntilUs(double tUs);

    //! Configures all joints with `config`; false unless every CONFIG is acknowledged.
    bool configureAll(const proto::JointConfig &config);
    //! Sends `setpoints` numbered from `firstSeq` in frames of up to 8, each after the
    //! previous one's ACK and within the firmware's free space; START after the first
    //! `startAfter` setpoints (0 = never). False on any NAK or timeout.
    bool stream(const QList<SetpointCdeg> &setpoints, uint16_t firstSeq, int startAfter);

    //! Sends HEARTBEAT every 25 ms while on. Turning it off waits for the last one's
    //! reply, so nothing the host sent is still in flight.
    void setHeartbeat(bool on);

    int frameCount() const { return static_cast<int>(m_frames.size()); }
    //! Every frame the firmware sent since start(), in order.
    const QList<RxFrame> &frames() const { return m_frames; }
    const QList<PwmEvent> &pwm() const { return m_pwm; }
    //! Emulated time at which the last host byte reached the MCU [us], -1 if none: the
    //! harness reports when a burst enters the UART, which delivers it at the baud rate.
    double lastByteUs() const;
    //! Bytes written to the port so far; the next frame's bytes start at this index.
    qint64 bytesSent() const { return m_bytesSent; }
    //! Emulated time at which host byte `index` (0-based) entered the UART [us]; waits
    //! for the harness's report; -1 after kWaitMs.
    double rxTimeUs(qint64 index);
    //! Earliest emulated time at which host byte `index` can have reached the MCU [us]:
    //! its chunk entered the UART at rxTimeUs and the bytes before it in the chunk go
    //! first, one kUartByteUs each. -1 after kWaitMs.
    double earliestArrivalUs(qint64 index);
    //! Latest emulated time reported by the harness [us].
    double nowUs() const { return m_nowUs; }
    //! Waits for `wallMs` of real time, processing events.
    static void wait(int wallMs);
    //! Pulse of `joint` at emulated time tUs according to the pwm events [us].
    double pulseAt(int joint, double tUs) const;
    //! Every pulse logged so far, in order (logEveryPulse(), pulselog.h); empty if none.
    QList<Pulse> pulses() const { return readPulseLog(pulseLogPath()); }
    //! When the firmware began TWI transfers (IMU reads), emulated [us].
    const QList<double> &twiStartsUs() const { return m_twiStartsUs; }
    //! STATUS frames received from frame index `from` on, in order.
    QList<proto::Status> statusesSince(int from) const;

private:
    uint8_t nextSeq() { return m_seq++; }
    void writeWire(const QByteArray &wire);
    void readHarness();
    void readPort();

    QStringList m_harnessArguments;
    QTemporaryDir m_dir;
    QProcess m_harness;
    QSerialPort m_port;
    QTimer m_heartbeat;
    proto::FrameDecoder m_decoder;
    proto::Hello m_hello;
    QByteArray m_harnessLine;
    QList<RxFrame> m_frames;
    QList<PwmEvent> m_pwm;
    QString pulseLogPath() const { return m_dir.filePath(QStringLiteral("pulses.csv")); }

    QList<double> m_twiStartsUs; //!< [us]
    bool m_logPulses = false;
    struct RxChunk
    {
        double tUs = 0.0; //!< [us]
        qint64 bytes = 0;
    };
    QList<RxChunk> m_rx; //!< host bytes entering the UART, in order
    qint64 m_bytesSent = 0;
    QString m_ptyPath;
    bool m_connected = false; //!< the harness saw the port open and reset the AVR
    double m_nowUs = 0.0;     //!< [us]
    uint8_t m_seq = 1;
    std::optional<uint8_t> m_lastHeartbeatSeq;
    bool m_heartbeatAnswered = true; //!< the last HEARTBEAT got its reply
    int m_heartbeatWaits = 0;        //!< timer ticks skipped waiting for that reply
};

//! Test-side oracle of the servo mapping (PROTOCOL.md): zeroPulse + direction · usPerDeg
//! · angle, clamped to [minPulse, maxPulse] [us].
double expectedPulseUs(const proto::JointConfig &config, int16_t angleCdeg);

} // namespace spoonbot::test
