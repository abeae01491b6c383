#include "cycle/cyclephase.h"

#include <array>

namespace spoonbot {

namespace {

//! In the order of CyclePhase.
constexpr std::array<const char *, 10> kNames{"to_home", "to_bowl", "dip",   "scoop",   "lift",
                                              "transit", "approach", "dwell", "retreat", "return"};

} // namespace

const char *phaseName(CyclePhase phase) { return kNames[static_cast<std::size_t>(phase)]; }

std::optional<CyclePhase> cyclePhaseFromName(const std::string &name)
{
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        if (name == kNames[i])
            return static_cast<CyclePhase>(i);
    }
    return std::nullopt;
}

} // namespace spoonbot
