#include "session/caregiverphase.h"

#include "cycle/cyclephase.h"

#include <QCoreApplication>

namespace spoonbot::session {

CaregiverPhase caregiverPhaseOf(const std::string &plannerPhase)
{
    const std::optional<CyclePhase> phase = cyclePhaseFromName(plannerPhase);
    if (!phase)
        return CaregiverPhase::None;
    switch (*phase) {
    case CyclePhase::ToHome:
    case CyclePhase::ToBowl: return CaregiverPhase::ToBowl;
    case CyclePhase::Dip:
    case CyclePhase::Scoop:
    case CyclePhase::Lift: return CaregiverPhase::Scooping;
    case CyclePhase::Transit:
    case CyclePhase::Approach: return CaregiverPhase::ToMouth;
    case CyclePhase::Dwell: return CaregiverPhase::Waiting;
    case CyclePhase::Retreat:
    case CyclePhase::Return: return CaregiverPhase::Returning;
    }
    return CaregiverPhase::None;
}

int stepNumber(CaregiverPhase phase) { return static_cast<int>(phase); }

QString displayName(CaregiverPhase phase)
{
    switch (phase) {
    case CaregiverPhase::None: return QCoreApplication::translate("CaregiverPhase", "Ready");
    case CaregiverPhase::ToBowl: return QCoreApplication::translate("CaregiverPhase", "To bowl");
    case CaregiverPhase::Scooping: return QCoreApplication::translate("CaregiverPhase", "Scooping");
    case CaregiverPhase::ToMouth: return QCoreApplication::translate("CaregiverPhase", "To mouth");
    case CaregiverPhase::Waiting: return QCoreApplication::translate("CaregiverPhase", "Waiting");
    case CaregiverPhase::Returning: return QCoreApplication::translate("CaregiverPhase", "Returning");
    case CaregiverPhase::Done: return QCoreApplication::translate("CaregiverPhase", "Done");
    }
    return {};
}

} // namespace spoonbot::session
