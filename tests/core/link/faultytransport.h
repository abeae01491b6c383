#pragma once
// A fault injector between the link and a transport: drops, corrupts (one bit flipped),
// duplicates or delays bytes in either direction, from a seeded generator, on a clock the
// test owns. pump() releases delayed bytes whose time has come.

#include "link/transport.h"

#include <QByteArray>

#include <deque>
#include <functional>
#include <memory>
#include <random>

namespace spoonbot::test {

struct FaultRates
{
    double dropPerByte = 0.0;      //!< probability a byte vanishes
    double corruptPerByte = 0.0;   //!< probability a byte gets one bit flipped
    double duplicatePerByte = 0.0; //!< probability a byte arrives twice
    double delayPerChunk = 0.0;    //!< probability a chunk is held back
    int delayMs = 0;               //!< [ms] how long a held chunk waits (order kept)
};

class FaultyTransport : public link::Transport
{
    Q_OBJECT
public:
    FaultyTransport(std::unique_ptr<link::Transport> inner, std::function<qint64()> nowMs, std::uint32_t seed);

    bool open(link::TransportFailure &failure, QString &message) override;
    void close() override { m_inner->close(); }
    bool isOpen() const override { return m_inner->isOpen(); }
    void write(const QByteArray &bytes) override;

    void setRates(const FaultRates &toRobot, const FaultRates &toHost);
    //! Cuts the cable: bytes to the robot vanish from now on.
    void sever() { m_severed = true; }
    void pump();

    int faultsInjected() const { return m_faults; }

private:
    struct Held
    {
        qint64 dueMs = 0;
        QByteArray bytes;
        bool toRobot = true;
    };

    QByteArray damage(const QByteArray &bytes, const FaultRates &rates);
    void pass(const QByteArray &bytes, bool toRobot, const FaultRates &rates);
    void deliver(const QByteArray &bytes, bool toRobot);

    std::unique_ptr<link::Transport> m_inner;
    std::function<qint64()> m_nowMs;
    std::mt19937 m_random;
    FaultRates m_toRobot;
    FaultRates m_toHost;
    std::deque<Held> m_held;
    bool m_severed = false;
    int m_faults = 0;
};

} // namespace spoonbot::test
