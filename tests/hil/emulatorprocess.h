#pragma once
// spoonbot-sim as a process for tests that talk to it through their own serial code (the
// robot link, avrdude): its pty, and the report it prints parsed — host bytes, pulses,
// port opens and MCU restarts, in emulated time.

#include "pulsechanges.h"

#include <QList>
#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>

#include <optional>

namespace spoonbot::test {

class EmulatorProcess
{
public:
    //! Runs `elf` ("-" = erased application flash) with `arguments` (e.g. --bootloader).
    explicit EmulatorProcess(const QString &elf = QStringLiteral(SPOONBOT_FIRMWARE_ELF),
                             const QStringList &arguments = {});
    ~EmulatorProcess() { kill(); }

    QString path() const { return m_dir.filePath(QStringLiteral("uart0")); }
    //! The pty exists; false after 20 s.
    bool ready();
    void kill();

    //! [us] emulated: the earliest the last host byte can have reached the MCU. The harness
    //! logs when a burst enters the UART's input queue, which delivers it at the baud rate
    //! (117647 baud with U2X: 85.0 us a byte), so the last byte of an n-byte burst arrives
    //! at least n bytes' time later.
    double lastRxUs() const { return m_lastRxUs; }
    double lastPwmChangeUs() const { return m_pulses.lastUs(); } //!< [us] emulated, pulsechanges.h
    double pulseUs(int joint) const { return m_pulses.pulseUs(joint); }
    //! [us] emulated times a host opened the pty (the MCU was reset, as DTR does).
    const QList<double> &opensUs() const { return m_opensUs; }
    //! [us] emulated times the MCU started at address 0 (a reset, or a bootloader's jump).
    const QList<double> &startsUs() const { return m_startsUs; }
    //! [us] emulated time of the first byte the MCU sent after `tUs`.
    std::optional<double> firstTxAfterUs(double tUs) const;

private:
    static constexpr double kUartByteUs = 10.0 / 117647.0 * 1e6; //!< [us] one 8N1 byte
    void read();

    QTemporaryDir m_dir;
    QProcess m_process;
    QByteArray m_line;
    bool m_pty = false;
    double m_lastRxUs = -1.0;
    PulseChanges m_pulses;
    QList<double> m_opensUs, m_startsUs, m_txUs;
};

} // namespace spoonbot::test
