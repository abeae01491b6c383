#pragma once
// run() and runUntil() for a test bench that advances an emulated clock one millisecond per
// stepMs() (CRTP: Bench defines stepMs and befriends SteppedRun<Bench>).

#include <functional>

namespace spoonbot::test {

template <typename Bench>
class SteppedRun
{
public:
    //! Runs the bench for `ms` emulated milliseconds.
    void run(int ms)
    {
        for (int i = 0; i < ms; ++i)
            bench().stepMs();
    }

    //! Runs until `done` holds or `maxMs` passed; true if it held.
    bool runUntil(const std::function<bool()> &done, int maxMs)
    {
        for (int i = 0; i < maxMs; ++i) {
            if (done())
                return true;
            bench().stepMs();
        }
        return done();
    }

private:
    Bench &bench() { return static_cast<Bench &>(*this); }
};

} // namespace spoonbot::test
