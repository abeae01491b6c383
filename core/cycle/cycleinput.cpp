#include "cycle/cycleinput.h"

namespace spoonbot {

SpeedSettings speedSettings(SpeedPreset preset)
{
    switch (preset) {
    case SpeedPreset::Gentle: return SpeedSettings{0.25, 150.0, PathLimits{40.0, 150.0, 1500.0}};
    case SpeedPreset::Normal: return SpeedSettings{0.5, 250.0, PathLimits{80.0, 300.0, 3000.0}};
    case SpeedPreset::Fast: return SpeedSettings{0.8, 400.0, PathLimits{120.0, 500.0, 5000.0}};
    }
    return SpeedSettings{};
}

const char *presetName(SpeedPreset preset)
{
    switch (preset) {
    case SpeedPreset::Gentle: return "gentle";
    case SpeedPreset::Normal: return "normal";
    case SpeedPreset::Fast: return "fast";
    }
    return "normal";
}

Result<SpeedPreset> parseSpeedPreset(const std::string &name)
{
    for (SpeedPreset p : {SpeedPreset::Gentle, SpeedPreset::Normal, SpeedPreset::Fast}) {
        if (name == presetName(p))
            return p;
    }
    return Error{ErrorCode::InvalidArgument, "speed preset '" + name + "' is unknown; use gentle, normal or fast"};
}

} // namespace spoonbot
