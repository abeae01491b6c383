#pragma once
// How soon the emulated arm held: the start of the last frame with a new pulse width
// (pulsechanges.h), and the spread of many such latencies for the record.

#include "hilsession.h"
#include "pulsechanges.h"

#include <QByteArray>
#include <QList>

#include <algorithm>
#include <cstdlib>

namespace spoonbot::test {

//! Start of the last frame with a new pulse width on any joint [us].
inline double lastChangeUs(const QList<PwmEvent> &pwm)
{
    PulseChanges changes;
    for (const PwmEvent &e : pwm)
        changes.add(e.tUs, e.joint, e.pulseUs);
    return changes.lastUs();
}

//! Runs of a repeated emulator measurement: SPOONBOT_HIL_RUNS, else `fallback`.
inline int hilRuns(int fallback)
{
    const int runs = qEnvironmentVariableIntValue("SPOONBOT_HIL_RUNS");
    return runs > 0 ? runs : fallback;
}

//! Prints min/median/p99/max of `valuesMs` [ms] under `what`.
inline void printSpread(const char *what, QList<double> valuesMs)
{
    if (valuesMs.isEmpty())
        return;
    std::sort(valuesMs.begin(), valuesMs.end());
    const auto at = [&](double q) { return valuesMs[qsizetype(q * double(valuesMs.size() - 1) + 0.5)]; };
    qInfo("%s over %lld runs [ms]: min %.3f  median %.3f  p99 %.3f  max %.3f", what,
          static_cast<long long>(valuesMs.size()), valuesMs.first(), at(0.5), at(0.99), valuesMs.last());
}

} // namespace spoonbot::test
