#pragma once
// A full disk for the length of a scope: no file of this process may grow past a limit, and a
// write beyond it fails with EFBIG (SIGXFSZ ignored) instead of killing the test.

#include <csignal>

#include <sys/resource.h>

namespace spoonbot::test {

class FileSizeLimit
{
public:
    explicit FileSizeLimit(rlim_t limitBytes)
    {
        m_oldHandler = std::signal(SIGXFSZ, SIG_IGN);
        if (getrlimit(RLIMIT_FSIZE, &m_old) != 0)
            return;
        rlimit tiny = m_old;
        tiny.rlim_cur = limitBytes;
        m_active = setrlimit(RLIMIT_FSIZE, &tiny) == 0;
    }
    ~FileSizeLimit()
    {
        if (m_active)
            setrlimit(RLIMIT_FSIZE, &m_old);
        std::signal(SIGXFSZ, m_oldHandler);
    }
    FileSizeLimit(const FileSizeLimit &) = delete;
    FileSizeLimit &operator=(const FileSizeLimit &) = delete;

    bool active() const { return m_active; }

private:
    rlimit m_old{};
    void (*m_oldHandler)(int) = SIG_DFL;
    bool m_active = false;
};

} // namespace spoonbot::test
