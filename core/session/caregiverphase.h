#pragma once
// The five steps a caregiver sees, from the planner's finer phase names.

#include <QString>

#include <string>

namespace spoonbot::session {

enum class CaregiverPhase {
    None,      //!< no cycle
    ToBowl,    //!< to_home, to_bowl
    Scooping,  //!< dip, scoop, lift
    ToMouth,   //!< transit, approach
    Waiting,   //!< dwell, or at the mouth until Done
    Returning, //!< retreat, return
    Done,      //!< the cycle ended at home
};

//! The caregiver's step of a planner phase ("scoop" → Scooping); None for unknown names.
CaregiverPhase caregiverPhaseOf(const std::string &plannerPhase);

//! 1..5 for ToBowl..Returning (the order on screen), 0 for None, 6 for Done.
int stepNumber(CaregiverPhase phase);

//! "To bowl", "Scooping", ... (translated).
QString displayName(CaregiverPhase phase);

} // namespace spoonbot::session
