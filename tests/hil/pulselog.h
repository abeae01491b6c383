#pragma once
// The harness's every-pulse log (spoonbot-sim --pulse-csv): one line per servo pulse,
// "rise_cycle,joint,width_cycles" in CPU cycles since power-up (16 per us).

#include <QList>
#include <QString>

namespace spoonbot::test {

struct Pulse
{
    quint64 riseCycle = 0;   //!< [CPU cycles]
    int joint = 0;
    quint64 widthCycles = 0; //!< [CPU cycles]
};

//! Every complete line of the log at `path`, in order; empty if it cannot be read.
QList<Pulse> readPulseLog(const QString &path);

} // namespace spoonbot::test
