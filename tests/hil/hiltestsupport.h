#pragma once
// What the emulator suites share: the calibration they configure and a session start
// that fails the test with the harness's reason.

#include "hilsession.h"

#include <QTest>

#include <memory>

namespace spoonbot::test {

//! A calibration with room to move: 10 us/deg around 1500 us, +-90 deg, 600 deg/s.
inline proto::JointConfig roomyConfig()
{
    proto::JointConfig config;
    config.zeroPulseUs = 1500;
    config.usPerDegX100 = 1000;
    config.direction = 1;
    config.minPulseUs = 500;
    config.maxPulseUs = 2500;
    config.minAngleCdeg = -9000;
    config.maxAngleCdeg = 9000;
    config.maxVelocityCdegS = 60000;
    return config;
}

//! Set-point sequence of a linear ramp: joint j moves by (j + 1) * stepCdeg per tick.
inline QList<SetpointCdeg> ramp(int ticks, int stepCdeg)
{
    QList<SetpointCdeg> setpoints;
    for (int k = 0; k < ticks; ++k) {
        SetpointCdeg s{};
        for (int j = 0; j < proto::kJointCount; ++j)
            s[static_cast<std::size_t>(j)] = static_cast<int16_t>((j + 1) * stepCdeg * k - 2000);
        setpoints.append(s);
    }
    return setpoints;
}

} // namespace spoonbot::test

//! Starts `session` (a std::unique_ptr<HilSession>) or fails the current test.
#define HIL_START(session)                                                               \
    do {                                                                                 \
        session = std::make_unique<spoonbot::test::HilSession>();                        \
        QString why;                                                                     \
        if (!session->start(&why))                                                       \
            QFAIL(qPrintable(why));                                                      \
    } while (false)
