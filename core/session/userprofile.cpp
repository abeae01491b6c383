#include "session/userprofile.h"

namespace spoonbot::session {

CycleParameters UserProfile::defaultParameters()
{
    CycleParameters p;
    p.preset = SpeedPreset::Gentle;
    p.dwellS = 0.0;
    return p;
}

bool UserProfile::bowlTaught(int bowl) const
{
    return bowl >= 0 && bowl < kBowlCount && bowls[static_cast<std::size_t>(bowl)].above.jointsDeg.has_value();
}

bool UserProfile::canFeed() const
{
    if (!homeDeg || !mouthDeg)
        return false;
    for (int b = 0; b < kBowlCount; ++b) {
        if (bowlTaught(b))
            return true;
    }
    return false;
}

Result<CycleRequest> toCycleRequest(const UserProfile &profile, int bowl)
{
    if (bowl < 0 || bowl >= kBowlCount) {
        return Error{ErrorCode::InvalidArgument,
                     "bowl " + std::to_string(bowl + 1) + " does not exist; bowls are 1 to " + std::to_string(kBowlCount)};
    }
    if (!profile.homeDeg)
        return Error{ErrorCode::InvalidArgument, "home is not taught yet"};
    if (!profile.mouthDeg)
        return Error{ErrorCode::InvalidArgument, "mouth is not taught yet"};
    if (!profile.bowlTaught(bowl))
        return Error{ErrorCode::InvalidArgument, "bowl " + std::to_string(bowl + 1) + " is not taught yet"};
    CycleRequest request;
    request.poses.home.jointsDeg = profile.homeDeg;
    request.poses.mouth.jointsDeg = profile.mouthDeg;
    request.poses.bowls.push_back(profile.bowls[static_cast<std::size_t>(bowl)]);
    request.parameters = profile.parameters;
    request.parameters.bowl = 0;
    return request;
}

} // namespace spoonbot::session
