#pragma once
// Commands a test writes to the harness's stdin, one per line, applied at the emulated
// time the harness reads them (it reports each edge with that time):
//   button open | button closed                     STOP button contact (open = pressed)
//   button bounce EDGES PERIOD_US                   a bouncing contact: EDGES changes
//                                                   from the present state, PERIOD_US apart
// Unknown lines are reported on stderr and ignored.

#include <string>

namespace sim {

class StopButtonPin;

class ControlInput
{
public:
    explicit ControlInput(StopButtonPin &button);

    //! Makes stdin non-blocking; call once.
    void open();
    //! Applies every complete line waiting on stdin.
    void service();

private:
    void apply(const std::string &line);

    StopButtonPin &m_button;
    std::string m_pending;
    bool m_closed = false; //!< stdin reached end of file
};

} // namespace sim
