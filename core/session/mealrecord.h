#pragma once
// What the meal log keeps: meals of one profile, each a list of bites. A bite is one press
// of Feed, from its start until the arm is home again or a stop ended it. Plain structs.

#include "session/caregiverphase.h"
#include "session/stopsource.h"

#include <QString>
#include <QtGlobal>

#include <array>
#include <optional>
#include <vector>

namespace spoonbot::session {

//! A Feed pressed this long [ms] after the meal's last one starts a new meal (30 min).
inline constexpr qint64 kMealIdleEndMs = 30LL * 60 * 1000;
//! The caregiver's steps a bite's time is split into: ToBowl .. Returning.
inline constexpr int kBitePhaseCount = 5;

struct BitePause
{
    CaregiverPhase phase = CaregiverPhase::None; //!< where it paused
    double durationS = 0.0; //!< [s] until Continue (or the stop that ended it)
};

struct BiteStop
{
    CaregiverPhase phase = CaregiverPhase::None; //!< where it stopped
    StopSource by = StopSource::Program;
};

struct BiteRecord
{
    qint64 startMs = 0; //!< [ms since the epoch, UTC] Feed pressed
    int bowl = 0;       //!< 0-based
    bool completed = false; //!< the arm came home; false = a stop or a lost link ended it
    //! [s] time in each step, ToBowl .. Returning (index = stepNumber() - 1), pauses included.
    std::array<double, kBitePhaseCount> phaseS{};
    std::vector<BitePause> pauses;
    std::optional<BiteStop> stop;
    //! [deg] largest angle between the spoon's up-normal and the force the IMU felt on the
    //! way to the mouth; empty without an IMU.
    std::optional<double> maxImuTiltDeg;

    //! [s] time the spoon spent at the mouth.
    double waitedAtMouthS() const;
    double durationS() const; //!< [s] all steps
};

struct MealRecord
{
    QString profile;
    qint64 startMs = 0;          //!< [ms since the epoch] its first Feed; also its id
    std::optional<qint64> endMs; //!< [ms since the epoch] End meal or the idle end; empty = open
    std::vector<BiteRecord> bites;
    int rests = 0;               //!< Rest pressed during the meal

    //! Bites of `bowl` (0-based), completed or not.
    int bitesOf(int bowl) const;
    int completedBites() const;
    int stops() const;
    //! [min] from the first Feed to the end (or to `nowMs` while open).
    double minutes(qint64 nowMs) const;
    //! [ms since the epoch] the newest Feed (or the start).
    qint64 lastFeedMs() const;
};

} // namespace spoonbot::session
