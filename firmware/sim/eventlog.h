#pragma once
// The harness's report, one line per event on stdout (flushed at once, for the tests)
// and the servo pulses also as CSV "time_us,joint,pulse_us" when a path is given:
//   pty <path>                     the pty the host should open
//   connect <t_us>                 a host opened the pty; the AVR was reset (as DTR does)
//   rx <t_us> <bytes>              bytes the host sent entered the UART at t
//   tx <t_us> <bytes>              bytes the firmware sent left the UART by t
//   pwm <t_us> <joint> <pulse_us>  from the frame starting at t the pulse is pulse_us
//                                  (0 = no pulse); printed only when it changes
//   reset <t_us>                   the firmware reset itself (watchdog)
// t_us is emulated time since power-up [us].

#include <cstdint>
#include <cstdio>
#include <string>

namespace sim {

class EventLog
{
public:
    //! Opens the CSV file unless `csvPath` is empty; false if it cannot be written.
    bool open(const std::string &csvPath);
    ~EventLog();

    void pty(const std::string &path);
    void connect(double tUs);
    void rx(double tUs, std::size_t bytes);
    void tx(double tUs, std::size_t bytes);
    void pwm(double tUs, int joint, double pulseUs);
    void reset(double tUs);

private:
    std::FILE *m_csv = nullptr;
};

} // namespace sim
