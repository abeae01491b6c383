#include "eventlog.h"

namespace sim {

bool EventLog::open(const std::string &csvPath)
{
    if (csvPath.empty())
        return true;
    m_csv = std::fopen(csvPath.c_str(), "w");
    if (!m_csv)
        return false;
    std::fprintf(m_csv, "time_us,joint,pulse_us\n");
    return true;
}

bool EventLog::openPulses(const std::string &csvPath)
{
    if (csvPath.empty())
        return true;
    m_pulseCsv = std::fopen(csvPath.c_str(), "w");
    if (!m_pulseCsv)
        return false;
    std::fprintf(m_pulseCsv, "rise_cycle,joint,width_cycles\n");
    return true;
}

EventLog::~EventLog()
{
    if (m_csv)
        std::fclose(m_csv);
    if (m_pulseCsv)
        std::fclose(m_pulseCsv);
}

void EventLog::pty(const std::string &path)
{
    std::printf("pty %s\n", path.c_str());
    std::fflush(stdout);
}

void EventLog::connect(double tUs)
{
    std::printf("connect %.1f\n", tUs);
    std::fflush(stdout);
}

void EventLog::rx(double tUs, std::size_t bytes)
{
    std::printf("rx %.1f %zu\n", tUs, bytes);
    std::fflush(stdout);
}

void EventLog::tx(double tUs, std::size_t bytes)
{
    std::printf("tx %.1f %zu\n", tUs, bytes);
    std::fflush(stdout);
}

void EventLog::pwm(double tUs, int joint, double pulseUs)
{
    std::printf("pwm %.1f %d %.1f\n", tUs, joint, pulseUs);
    std::fflush(stdout);
    if (m_csv)
        std::fprintf(m_csv, "%.1f,%d,%.1f\n", tUs, joint, pulseUs);
}

void EventLog::reset(double tUs)
{
    std::printf("reset %.1f\n", tUs);
    std::fflush(stdout);
}

void EventLog::twiStart(double tUs)
{
    std::printf("twi %.1f\n", tUs);
    std::fflush(stdout);
}

void EventLog::pulse(uint64_t riseCycle, int joint, uint64_t widthCycles)
{
    // Flushed by the line, so a test can read the file while the harness runs.
    if (m_pulseCsv && std::fprintf(m_pulseCsv, "%llu,%d,%llu\n", static_cast<unsigned long long>(riseCycle),
                                   joint, static_cast<unsigned long long>(widthCycles)) > 0)
        std::fflush(m_pulseCsv);
}

} // namespace sim
