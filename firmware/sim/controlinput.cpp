#include "controlinput.h"

#include "stopbuttonpin.h"

#include <cstdio>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace sim {

ControlInput::ControlInput(StopButtonPin &button) : m_button(button) {}

void ControlInput::open()
{
    ::fcntl(STDIN_FILENO, F_SETFL, ::fcntl(STDIN_FILENO, F_GETFL) | O_NONBLOCK);
}

void ControlInput::service()
{
    if (m_closed)
        return;
    char buffer[256];
    const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof buffer);
    if (n == 0)
        m_closed = true;
    if (n <= 0)
        return;
    m_pending.append(buffer, static_cast<std::size_t>(n));
    std::size_t end;
    while ((end = m_pending.find('\n')) != std::string::npos) {
        apply(m_pending.substr(0, end));
        m_pending.erase(0, end + 1);
    }
}

void ControlInput::apply(const std::string &line)
{
    std::istringstream words(line);
    std::string device, action;
    words >> device >> action;
    if (device == "button" && (action == "open" || action == "closed")) {
        m_button.setOpen(action == "open");
        return;
    }
    int edges = 0;
    double periodUs = 0.0;
    if (device == "button" && action == "bounce" && (words >> edges >> periodUs) && edges > 0
        && periodUs > 0.0) {
        m_button.bounce(edges, periodUs);
        return;
    }
    std::fprintf(stderr, "spoonbot-sim: ignored command \"%s\"\n", line.c_str());
}

} // namespace sim
