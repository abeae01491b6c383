#include "session/mealrecord.h"

#include <algorithm>
#include <numeric>

namespace spoonbot::session {

double BiteRecord::waitedAtMouthS() const
{
    return phaseS[static_cast<std::size_t>(stepNumber(CaregiverPhase::Waiting) - 1)];
}

double BiteRecord::durationS() const { return std::accumulate(phaseS.begin(), phaseS.end(), 0.0); }

int MealRecord::bitesOf(int bowl) const
{
    return static_cast<int>(std::count_if(bites.begin(), bites.end(), [bowl](const BiteRecord &b) { return b.bowl == bowl; }));
}

int MealRecord::completedBites() const
{
    return static_cast<int>(std::count_if(bites.begin(), bites.end(), [](const BiteRecord &b) { return b.completed; }));
}

int MealRecord::stops() const
{
    return static_cast<int>(std::count_if(bites.begin(), bites.end(), [](const BiteRecord &b) { return b.stop.has_value(); }));
}

double MealRecord::minutes(qint64 nowMs) const
{
    return static_cast<double>(std::max<qint64>(0, endMs.value_or(nowMs) - startMs)) / 60000.0;
}

qint64 MealRecord::lastFeedMs() const { return bites.empty() ? startMs : bites.back().startMs; }

} // namespace spoonbot::session
