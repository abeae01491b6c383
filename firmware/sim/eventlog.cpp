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

EventLog::~EventLog()
{
    if (m_csv)
        std::fclose(m_csv);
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

} // namespace sim
