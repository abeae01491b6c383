#include "ptybridge.h"

#include "eventlog.h"

#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace sim {

PtyBridge::PtyBridge(avr_t *avr, EventLog &log) : m_avr(avr), m_log(log) {}

PtyBridge::~PtyBridge()
{
    if (!m_linkPath.empty())
        ::unlink(m_linkPath.c_str());
    if (m_master >= 0)
        ::close(m_master);
}

bool PtyBridge::open(const std::string &linkPath, char uartName)
{
    int slave = -1;
    char name[128] = {};
    if (::openpty(&m_master, &slave, name, nullptr, nullptr) != 0) {
        std::fprintf(stderr, "spoonbot-sim: openpty failed: %s\n", std::strerror(errno));
        return false;
    }
    termios raw{};
    ::tcgetattr(slave, &raw);
    ::cfmakeraw(&raw);
    ::tcsetattr(slave, TCSANOW, &raw);
    // Closing our slave handle lets poll() report POLLHUP until a host opens the pty,
    // which is how a host connection (the Mega's DTR auto-reset) is recognised.
    ::close(slave);
    ::fcntl(m_master, F_SETFL, ::fcntl(m_master, F_GETFL) | O_NONBLOCK);
    m_slavePath = name;

    ::unlink(linkPath.c_str());
    if (::symlink(m_slavePath.c_str(), linkPath.c_str()) != 0) {
        std::fprintf(stderr, "spoonbot-sim: cannot link %s to %s: %s\n", linkPath.c_str(),
                     m_slavePath.c_str(), std::strerror(errno));
        return false;
    }
    m_linkPath = linkPath;

    uint32_t flags = 0;
    avr_ioctl(m_avr, AVR_IOCTL_UART_GET_FLAGS(uartName), &flags);
    flags &= ~(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP); // raw bytes, paced by us
    avr_ioctl(m_avr, AVR_IOCTL_UART_SET_FLAGS(uartName), &flags);

    m_uartIrq = avr_io_getirq(m_avr, AVR_IOCTL_UART_GETIRQ(uartName), 0);
    if (!m_uartIrq) {
        std::fprintf(stderr, "spoonbot-sim: the MCU has no UART%c\n", uartName);
        return false;
    }
    avr_irq_register_notify(m_uartIrq + UART_IRQ_OUTPUT, &PtyBridge::onOutput, this);
    avr_irq_register_notify(m_uartIrq + UART_IRQ_OUT_XON, &PtyBridge::onXon, this);
    avr_irq_register_notify(m_uartIrq + UART_IRQ_OUT_XOFF, &PtyBridge::onXoff, this);
    return true;
}

double PtyBridge::nowUs() const
{
    return static_cast<double>(m_avr->cycle) * 1e6 / m_avr->frequency;
}

void PtyBridge::onOutput(avr_irq_t *, uint32_t value, void *param)
{
    static_cast<PtyBridge *>(param)->m_toHost.push_back(static_cast<uint8_t>(value));
}

void PtyBridge::onXon(avr_irq_t *, uint32_t, void *param)
{
    static_cast<PtyBridge *>(param)->m_avrReady = true;
}

void PtyBridge::onXoff(avr_irq_t *, uint32_t, void *param)
{
    static_cast<PtyBridge *>(param)->m_avrReady = false;
}

bool PtyBridge::service(int timeoutMs)
{
    pollfd pfd{m_master, POLLIN, 0};
    const bool wasConnected = m_connected;
    if (::poll(&pfd, 1, m_connected ? timeoutMs : 0) < 0 && errno != EINTR)
        return false;
    m_connected = !(pfd.revents & POLLHUP);
    if (m_connected && !wasConnected)
        return true;
    if (!m_connected) {
        // Nobody listens: what the firmware sends is lost, as on an unplugged cable.
        m_toHost.clear();
        m_toAvr.clear();
        if (timeoutMs > 0)
            ::usleep(static_cast<useconds_t>(timeoutMs) * 1000);
        return false;
    }
    if (pfd.revents & POLLIN) {
        uint8_t buffer[512];
        const ssize_t n = ::read(m_master, buffer, sizeof buffer);
        if (n > 0)
            m_toAvr.insert(m_toAvr.end(), buffer, buffer + n);
    }
    feedAvr();
    flushToHost();
    return false;
}

void PtyBridge::feedAvr()
{
    std::size_t fed = 0;
    while (m_avrReady && !m_toAvr.empty()) {
        const uint8_t byte = m_toAvr.front();
        m_toAvr.pop_front();
        avr_raise_irq(m_uartIrq + UART_IRQ_INPUT, byte); // may call onXoff() re-entrantly
        ++fed;
    }
    if (fed > 0)
        m_log.rx(nowUs(), fed);
}

void PtyBridge::flushToHost()
{
    std::size_t sent = 0;
    while (!m_toHost.empty()) {
        uint8_t chunk[512];
        std::size_t n = 0;
        while (n < sizeof chunk && n < m_toHost.size()) {
            chunk[n] = m_toHost[n];
            ++n;
        }
        const ssize_t written = ::write(m_master, chunk, n);
        if (written <= 0)
            break; // the host's queue is full; try again on the next pass
        m_toHost.erase(m_toHost.begin(), m_toHost.begin() + written);
        sent += static_cast<std::size_t>(written);
    }
    if (sent > 0)
        m_log.tx(nowUs(), sent);
}

} // namespace sim
