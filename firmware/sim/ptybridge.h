#pragma once
// Bridges the emulated UART0 to a pseudo-terminal. Written instead of simavr's
// uart_pty, which can wedge on multi-kilobyte bursts: bytes go to the AVR only while
// its receive FIFO signals XON, and output is buffered without limit on our side.

#include <cstdint>
#include <deque>
#include <string>

struct avr_t;
struct avr_irq_t;

namespace sim {

class EventLog;

class PtyBridge
{
public:
    PtyBridge(avr_t *avr, EventLog &log);
    ~PtyBridge();
    PtyBridge(const PtyBridge &) = delete;
    PtyBridge &operator=(const PtyBridge &) = delete;

    //! Opens the pty, links `linkPath` to it and hooks UART `uartName` ('0'); false
    //! (with a message on stderr) on failure.
    bool open(const std::string &linkPath, char uartName);

    //! Path of the slave side (/dev/pts/N).
    const std::string &slavePath() const { return m_slavePath; }

    //! Moves bytes both ways; waits up to `timeoutMs` for host input [ms]. Returns true,
    //! before moving any byte, when a host has just opened the pty: the caller resets
    //! the AVR as the Mega's DTR auto-reset does.
    bool service(int timeoutMs);

private:
    static void onOutput(avr_irq_t *irq, uint32_t value, void *param);
    static void onXon(avr_irq_t *irq, uint32_t value, void *param);
    static void onXoff(avr_irq_t *irq, uint32_t value, void *param);

    void feedAvr();
    void flushToHost();
    double nowUs() const;

    avr_t *m_avr = nullptr;
    EventLog &m_log;
    int m_master = -1;
    std::string m_slavePath;
    std::string m_linkPath;
    avr_irq_t *m_uartIrq = nullptr; //!< first of the UART's IRQs
    bool m_avrReady = false;        //!< XON seen and no XOFF since
    bool m_connected = false;
    std::deque<uint8_t> m_toAvr;
    std::deque<uint8_t> m_toHost;
};

} // namespace sim
