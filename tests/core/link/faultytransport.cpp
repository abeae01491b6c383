#include "faultytransport.h"

namespace spoonbot::test {

FaultyTransport::FaultyTransport(std::unique_ptr<link::Transport> inner, std::function<qint64()> nowMs,
                                 std::uint32_t seed)
    : m_inner(std::move(inner)), m_nowMs(std::move(nowMs)), m_random(seed)
{
    connect(m_inner.get(), &link::Transport::bytesReceived, this,
            [this](const QByteArray &bytes) { pass(bytes, false, m_toHost); });
    connect(m_inner.get(), &link::Transport::lost, this, &link::Transport::lost);
}

bool FaultyTransport::open(link::TransportFailure &failure, QString &message)
{
    return m_inner->open(failure, message);
}

void FaultyTransport::write(const QByteArray &bytes)
{
    if (!m_severed)
        pass(bytes, true, m_toRobot);
}

void FaultyTransport::setRates(const FaultRates &toRobot, const FaultRates &toHost)
{
    m_toRobot = toRobot;
    m_toHost = toHost;
}

QByteArray FaultyTransport::damage(const QByteArray &bytes, const FaultRates &rates)
{
    std::uniform_real_distribution<double> chance(0.0, 1.0);
    QByteArray out;
    for (const char byte : bytes) {
        if (chance(m_random) < rates.dropPerByte) {
            ++m_faults;
            continue;
        }
        char value = byte;
        if (chance(m_random) < rates.corruptPerByte) {
            value = static_cast<char>(value ^ (1 << (m_random() % 8)));
            ++m_faults;
        }
        out.append(value);
        if (chance(m_random) < rates.duplicatePerByte) {
            out.append(value);
            ++m_faults;
        }
    }
    return out;
}

void FaultyTransport::pass(const QByteArray &bytes, bool toRobot, const FaultRates &rates)
{
    const QByteArray damaged = damage(bytes, rates);
    std::uniform_real_distribution<double> chance(0.0, 1.0);
    const bool hold = chance(m_random) < rates.delayPerChunk;
    if (hold)
        ++m_faults;
    // Bytes behind a held chunk wait too: a delay never reorders a byte stream.
    if (hold || !m_held.empty())
        m_held.push_back(Held{m_nowMs() + (hold ? rates.delayMs : 0), damaged, toRobot});
    else
        deliver(damaged, toRobot);
}

void FaultyTransport::pump()
{
    while (!m_held.empty() && m_held.front().dueMs <= m_nowMs()) {
        const Held held = m_held.front();
        m_held.pop_front();
        deliver(held.bytes, held.toRobot);
    }
}

void FaultyTransport::deliver(const QByteArray &bytes, bool toRobot)
{
    if (bytes.isEmpty())
        return;
    if (toRobot)
        m_inner->write(bytes);
    else
        emit bytesReceived(bytes);
}

} // namespace spoonbot::test
