#include "session/caregiverphase.h"

#include <QCoreApplication>

#include <map>

namespace spoonbot::session {

CaregiverPhase caregiverPhaseOf(const std::string &plannerPhase)
{
    static const std::map<std::string, CaregiverPhase> phases = {
        {"to_home", CaregiverPhase::ToBowl},   {"to_bowl", CaregiverPhase::ToBowl},
        {"dip", CaregiverPhase::Scooping},     {"scoop", CaregiverPhase::Scooping},
        {"lift", CaregiverPhase::Scooping},    {"transit", CaregiverPhase::ToMouth},
        {"approach", CaregiverPhase::ToMouth}, {"dwell", CaregiverPhase::Waiting},
        {"retreat", CaregiverPhase::Returning}, {"return", CaregiverPhase::Returning},
    };
    const auto it = phases.find(plannerPhase);
    return it == phases.end() ? CaregiverPhase::None : it->second;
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
