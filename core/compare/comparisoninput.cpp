#include "compare/comparisoninput.h"

namespace spoonbot {

ComparisonInput tableVIIInput(const JointVector &holdDeg)
{
    ComparisonInput input;
    input.startDeg = holdDeg;
    input.goalDeg = holdDeg;
    input.startDeg[4] = -101.0;
    input.goalDeg[4] = 0.5;
    input.durationS = 6.0;
    for (const char *name : {"parabolic", "cubic", "septic", "nonic"})
        input.profiles.push_back(parseProfile(name).value());
    return input;
}

} // namespace spoonbot
