#pragma once
// One person's taught poses and feeding preferences. A pose is empty until it is taught;
// a cycle needs home, mouth and the chosen bowl.

#include "common/error.h"
#include "common/types.h"
#include "cycle/cycleinput.h"

#include <QString>

#include <array>
#include <optional>

namespace spoonbot::session {

//! Bowls a profile can teach (the caregiver screen shows one button each).
inline constexpr int kBowlCount = 4;

struct UserProfile
{
    QString name;
    std::optional<JointVector> homeDeg;  //!< [deg] empty = not taught
    //! Taught when its above.jointsDeg is set (a profile keeps joint angles, never tip poses).
    std::array<BowlPose, kBowlCount> bowls{};
    std::optional<JointVector> mouthDeg; //!< [deg] empty = not taught
    //! [deg] where Rest parks the arm, away from the face; empty = at home.
    std::optional<JointVector> restDeg;
    //! Speed preset, dwell (0 = wait for Done) and the rest; `bowl` is ignored (Feed chooses).
    CycleParameters parameters = defaultParameters();
    //! With a timed wait at the mouth (dwellS > 0): Done may end it early.
    bool doneEndsWait = false;

    //! Gentle, and waiting at the mouth until the caregiver presses Done.
    static CycleParameters defaultParameters();

    bool bowlTaught(int bowl) const;
    //! Home, mouth and at least one bowl are taught.
    bool canFeed() const;
};

//! What the cycle planner needs for one press of Feed.
struct CycleRequest
{
    FeedingPoses poses;         //!< holds only the chosen bowl
    CycleParameters parameters; //!< the profile's; bowl 0 of poses
};

//! The cycle to `bowl` (0-based); InvalidArgument naming what is not taught yet.
Result<CycleRequest> toCycleRequest(const UserProfile &profile, int bowl);

} // namespace spoonbot::session
