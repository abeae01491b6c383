#include "hilsession.h"

#include <QTest>

#include <algorithm>
#include <cmath>

namespace spoonbot::test {

namespace {

constexpr int kHarnessStartMs = 20000; //!< [ms] wall time for the pty to appear
constexpr int kHelloAttempts = 5;
constexpr int kHelloWaitMs = 5000; //!< [ms] wall time per HELLO_REQUEST
constexpr int kHeartbeatMs = 25; //!< [ms] well inside the 100 ms interval, even when busy
constexpr int kHeartbeatPatience = 8; //!< [heartbeat intervals] before a reply counts lost

bool isReply(uint8_t type)
{
    using proto::MsgType;
    return type == static_cast<uint8_t>(MsgType::Hello) || type == static_cast<uint8_t>(MsgType::Ack)
           || type == static_cast<uint8_t>(MsgType::Nak)
           || type == static_cast<uint8_t>(MsgType::ConfigAck);
}

} // namespace

HilSession::~HilSession()
{
    m_heartbeat.stop();
    m_port.close();
    if (m_harness.state() != QProcess::NotRunning) {
        m_harness.terminate();
        if (!m_harness.waitForFinished(3000))
            m_harness.kill();
        m_harness.waitForFinished(1000);
    }
}

bool HilSession::start(QString *why)
{
    const QString link = m_dir.filePath(QStringLiteral("uart0"));
    connect(&m_harness, &QProcess::readyReadStandardOutput, this, &HilSession::readHarness);
    m_harness.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    QStringList arguments = QStringList{QStringLiteral(SPOONBOT_FIRMWARE_ELF), link} + m_harnessArguments;
    if (m_logPulses)
        arguments << QStringLiteral("--pulse-csv") << pulseLogPath();
    m_harness.start(QStringLiteral(SPOONBOT_SIM_PATH), arguments);
    if (!QTest::qWaitFor([this] { return !m_ptyPath.isEmpty(); }, kHarnessStartMs)) {
        *why = QStringLiteral("spoonbot-sim printed no pty within %1 ms").arg(kHarnessStartMs);
        return false;
    }
    m_port.setPortName(link);
    m_port.setBaudRate(QSerialPort::Baud115200);
    if (!m_port.open(QIODevice::ReadWrite)) {
        *why = QStringLiteral("cannot open %1: %2").arg(link, m_port.errorString());
        return false;
    }
    connect(&m_port, &QSerialPort::readyRead, this, &HilSession::readPort);
    // One heartbeat in flight at most, as the protocol's flow control asks: on a loaded
    // machine the timer outruns the emulation, and a burst of heartbeats would make the
    // firmware drop replies and STATUS (each ACK is twice a HEARTBEAT's size). One
    // unanswered for kHeartbeatPatience intervals counts lost.
    connect(&m_heartbeat, &QTimer::timeout, this, [this] {
        if (!m_heartbeatAnswered && ++m_heartbeatWaits < kHeartbeatPatience)
            return;
        m_heartbeatAnswered = false;
        m_heartbeatWaits = 0;
        m_lastHeartbeatSeq = sendCommand(proto::MsgType::Heartbeat);
    });
    m_heartbeat.setInterval(kHeartbeatMs);
    if (!QTest::qWaitFor([this] { return m_connected; }, kHarnessStartMs)) {
        *why = QStringLiteral("the harness did not see the port open");
        return false;
    }
    // The boot HELLO may race the open; ask for one, as a host must be able to, and ask
    // again if the request was lost while the pty settled.
    for (int attempt = 0; attempt < kHelloAttempts; ++attempt) {
        sendRaw(QByteArray(1, '\0'));
        const auto reply = waitReply(sendCommand(proto::MsgType::HelloRequest), kHelloWaitMs);
        const auto hello = reply ? unpackFrame<proto::Hello>(*reply) : std::nullopt;
        if (hello) {
            m_hello = *hello;
            return true;
        }
    }
    *why = QStringLiteral("no HELLO in answer to %1 HELLO_REQUESTs").arg(kHelloAttempts);
    return false;
}

uint8_t HilSession::sendCommand(proto::MsgType type)
{
    uint8_t wire[proto::kMaxWireFrameBytes];
    const uint8_t seq = nextSeq();
    writeWire(QByteArray(reinterpret_cast<const char *>(wire),
                         proto::encodeFrame(type, seq, nullptr, 0, wire, sizeof wire)));
    return seq;
}

void HilSession::sendRaw(const QByteArray &wire)
{
    writeWire(wire);
}

void HilSession::writeWire(const QByteArray &wire)
{
    m_bytesSent += wire.size();
    m_port.write(wire);
    m_port.flush();
}

std::optional<RxFrame> HilSession::waitReply(uint8_t seq, int timeoutMs)
{
    const int from = frameCount();
    std::optional<RxFrame> found;
    // A reply can only follow its frame, but it may have arrived before this call.
    const int searchFrom = std::max(0, from - 8);
    const bool arrived = QTest::qWaitFor(
        [&] {
            for (int i = searchFrom; i < frameCount(); ++i) {
                if (isReply(m_frames[i].type) && m_frames[i].seq == seq) {
                    found = m_frames[i];
                    return true;
                }
            }
            return false;
        },
        timeoutMs);
    return arrived ? found : std::nullopt;
}

std::optional<proto::Nak> HilSession::waitAnonymousNak(int from, int timeoutMs)
{
    std::optional<proto::Nak> found;
    const bool arrived = QTest::qWaitFor(
        [&] {
            for (int i = from; i < frameCount(); ++i) {
                const auto nak = unpackFrame<proto::Nak>(m_frames[i]);
                if (nak && nak->rejectedType == 0) {
                    found = nak;
                    return true;
                }
            }
            return false;
        },
        timeoutMs);
    return arrived ? found : std::nullopt;
}

std::optional<proto::Status>
HilSession::waitStatus(int from, const std::function<bool(const proto::Status &)> &accept,
                       int timeoutMs)
{
    std::optional<proto::Status> found;
    const bool arrived = QTest::qWaitFor(
        [&] {
            for (int i = from; i < frameCount(); ++i) {
                const auto status = unpackFrame<proto::Status>(m_frames[i]);
                if (status && accept(*status)) {
                    found = status;
                    return true;
                }
            }
            return false;
        },
        timeoutMs);
    return arrived ? found : std::nullopt;
}

bool HilSession::configureAll(const proto::JointConfig &config)
{
    for (uint8_t joint = 0; joint < proto::kJointCount; ++joint) {
        proto::Config message;
        message.joint = joint;
        message.config = config;
        const auto reply = waitReply(send(message));
        if (!reply || !unpackFrame<proto::ConfigAck>(*reply))
            return false;
    }
    return true;
}

bool HilSession::stream(const QList<SetpointCdeg> &setpoints, uint16_t firstSeq, int startAfter)
{
    uint8_t freeSetpoints = static_cast<uint8_t>(m_hello.bufferSetpoints);
    int sent = 0;
    while (sent < setpoints.size()) {
        int count = std::min<int>(proto::kMaxSetpointsPerFrame, int(setpoints.size()) - sent);
        if (startAfter > sent)
            count = std::min(count, startAfter - sent);
        if (count > freeSetpoints) {
            // Wait for the player to make room; STATUS reports it every 100 ms.
            const auto status = waitStatus(frameCount(), [count](const proto::Status &s) {
                return s.freeSetpoints >= count;
            });
            if (!status)
                return false;
            freeSetpoints = status->freeSetpoints;
        }
        proto::Setpoints message;
        message.firstSeq = static_cast<uint16_t>(firstSeq + sent);
        message.count = static_cast<uint8_t>(count);
        for (int k = 0; k < count; ++k)
            std::copy(setpoints[sent + k].begin(), setpoints[sent + k].end(), message.angleCdeg[k]);
        const auto reply = waitReply(send(message));
        const auto ack = reply ? unpackFrame<proto::Ack>(*reply) : std::nullopt;
        if (!ack)
            return false;
        freeSetpoints = ack->freeSetpoints;
        sent += count;
        if (sent == startAfter) {
            const auto started = waitReply(sendCommand(proto::MsgType::Start));
            if (!started || !unpackFrame<proto::Ack>(*started))
                return false;
        }
    }
    return true;
}

void HilSession::setHeartbeat(bool on)
{
    if (on) {
        m_heartbeat.start();
        return;
    }
    m_heartbeat.stop();
    if (m_lastHeartbeatSeq)
        waitReply(*m_lastHeartbeatSeq);
    m_lastHeartbeatSeq.reset();
    m_heartbeatAnswered = true;
    QTest::qWait(50); // and the harness's report of its bytes has been read
}

bool HilSession::waitUntilUs(double tUs)
{
    return QTest::qWaitFor([&] { return m_nowUs > tUs; }, kWaitMs);
}

void HilSession::wait(int wallMs)
{
    QTest::qWait(wallMs);
}

double HilSession::lastByteUs() const
{
    return m_rx.isEmpty() ? -1.0 : m_rx.last().tUs + double(m_rx.last().bytes) * kUartByteUs;
}

double HilSession::rxTimeUs(qint64 index)
{
    double tUs = -1.0;
    const bool reported = QTest::qWaitFor(
        [&] {
            qint64 end = 0;
            for (const RxChunk &chunk : m_rx) {
                end += chunk.bytes;
                if (index < end) {
                    tUs = chunk.tUs;
                    return true;
                }
            }
            return false;
        },
        kWaitMs);
    return reported ? tUs : -1.0;
}

double HilSession::earliestArrivalUs(qint64 index)
{
    if (rxTimeUs(index) < 0.0)
        return -1.0;
    qint64 first = 0;
    for (const RxChunk &chunk : m_rx) {
        if (index < first + chunk.bytes)
            return chunk.tUs + double(index - first) * kUartByteUs;
        first += chunk.bytes;
    }
    return -1.0;
}

double HilSession::pulseAt(int joint, double tUs) const
{
    double pulse = 0.0;
    for (const PwmEvent &event : m_pwm) {
        if (event.tUs > tUs)
            break;
        if (event.joint == joint)
            pulse = event.pulseUs;
    }
    return pulse;
}

QList<proto::Status> HilSession::statusesSince(int from) const
{
    QList<proto::Status> statuses;
    for (int i = from; i < frameCount(); ++i) {
        if (const auto status = unpackFrame<proto::Status>(m_frames[i]))
            statuses.append(*status);
    }
    return statuses;
}

void HilSession::readHarness()
{
    m_harnessLine += m_harness.readAllStandardOutput();
    int end;
    while ((end = m_harnessLine.indexOf('\n')) >= 0) {
        const QList<QByteArray> fields = m_harnessLine.left(end).split(' ');
        m_harnessLine.remove(0, end + 1);
        const QByteArray &kind = fields.value(0);
        if (kind == "pty" && fields.size() == 2) {
            m_ptyPath = QString::fromUtf8(fields[1]);
            continue;
        }
        if (fields.size() < 2 || !(kind == "pwm" || kind == "rx" || kind == "tx" || kind == "twi"
                                   || kind == "connect" || kind == "reset"))
            continue; // simavr's own chatter ("Loaded ... .text")
        const double tUs = fields[1].toDouble();
        m_nowUs = std::max(m_nowUs, tUs);
        if (kind == "pwm" && fields.size() == 4)
            m_pwm.append({tUs, fields[2].toInt(), fields[3].toDouble()});
        else if (kind == "rx" && fields.size() == 3)
            m_rx.append({tUs, fields[2].toLongLong()});
        else if (kind == "twi")
            m_twiStartsUs.append(tUs);
        else if (kind == "connect")
            m_connected = true;
        else if (kind == "reset")
            qWarning("the firmware reset itself (watchdog) at %.1f us", tUs);
    }
}

void HilSession::readPort()
{
    const QByteArray bytes = m_port.readAll();
    for (const char c : bytes) {
        if (m_decoder.feed(static_cast<uint8_t>(c)) != proto::FrameDecoder::Result::FrameReady)
            continue;
        const proto::Frame &frame = m_decoder.frame();
        if (isReply(frame.type) && m_lastHeartbeatSeq && frame.seq == *m_lastHeartbeatSeq)
            m_heartbeatAnswered = true;
        m_frames.append({frame.type, frame.seq,
                         QByteArray(reinterpret_cast<const char *>(frame.body), frame.bodyLength)});
    }
}

double expectedPulseUs(const proto::JointConfig &config, int16_t angleCdeg)
{
    const double pulse = config.zeroPulseUs
                         + config.direction * (config.usPerDegX100 / 100.0) * (angleCdeg / 100.0);
    return std::clamp(std::round(2.0 * pulse) / 2.0, static_cast<double>(config.minPulseUs),
                      static_cast<double>(config.maxPulseUs));
}

} // namespace spoonbot::test
