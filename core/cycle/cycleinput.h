#pragma once
// What one press of Feed needs: the taught poses and the cycle parameters.

#include "common/types.h"
#include "cycle/cartesianline.h"
#include "cycle/viaplanner.h"
#include "kinematics/spoontarget.h"
#include "trajectory/profilespec.h"

#include <optional>
#include <string>
#include <vector>

namespace spoonbot {

//! A pose taught by jogging (joint angles) or typed as a spoon tip pose.
struct TaughtPose
{
    std::optional<JointVector> jointsDeg; //!< [deg] if taught by jogging; wins over tip
    SpoonTarget tip;                      //!< used when jointsDeg is empty (solved by IK)
};

struct BowlPose
{
    TaughtPose above;             //!< the spoon above the bowl
    double dipDepthMm = 20.0;     //!< [mm] >= 0, straight down into the food
    double scoopLengthMm = 15.0;  //!< [mm] >= 0, drag along the spoon's heading at the bottom
};

struct FeedingPoses
{
    TaughtPose home;
    std::vector<BowlPose> bowls; //!< at least one
    TaughtPose mouth;            //!< the spoon tip delivery pose
};

//! Speed presets. Joint-space legs use a fraction of every joint's velocity, acceleration
//! and jerk limits and are slowed further until the tip stays under a speed; the bowl lines
//! (dip, scoop, lift) use tip limits:
//!            joint fraction  leg tip speed  bowl lines
//!   gentle:  0.25            150 mm/s        40 mm/s, 150 mm/s^2, 1500 mm/s^3
//!   normal:  0.5             250 mm/s        80 mm/s, 300 mm/s^2, 3000 mm/s^3
//!   fast:    0.8             400 mm/s       120 mm/s, 500 mm/s^2, 5000 mm/s^3
enum class SpeedPreset { Gentle, Normal, Fast };

struct SpeedSettings
{
    double jointLimitFraction = 0.5; //!< (0, 1] of the joint rate limits
    double legTipSpeedMmS = 250.0;   //!< [mm/s] tip speed cap of the joint-space legs
    PathLimits bowlPath;             //!< tip limits of dip, scoop and lift
};

SpeedSettings speedSettings(SpeedPreset preset);
//! "gentle" / "normal" / "fast"
const char *presetName(SpeedPreset preset);
Result<SpeedPreset> parseSpeedPreset(const std::string &name);

struct CycleParameters
{
    ProfileSpec profile;                   //!< stop-mode segments and the time scaling of every line
    SpeedPreset preset = SpeedPreset::Normal;
    ViaMode mode = ViaMode::Smooth;        //!< joint-space legs
    double approachDistanceMm = 30.0;      //!< [mm] > 0, straight final approach to the mouth
    double approachSpeedMmS = 30.0;        //!< [mm/s] > 0, tip speed of approach and retreat
    double approachAccelMmS2 = 60.0;       //!< [mm/s^2] > 0
    double dwellS = 2.0;                   //!< [s] >= 0 at the mouth; 0 = wait for an explicit continue
    int bowl = 0;                          //!< 0-based index into FeedingPoses::bowls
    double maxTiltDeg = 5.0;               //!< [deg] allowed spoon tilt from level while carrying food
    //! [deg] allowed spill angle while carrying: the joint legs are slowed until the tip
    //! acceleration stays under 0.9 g sin(maxSpillAngleDeg), which bounds it with a level spoon.
    double maxSpillAngleDeg = 10.0;
};

} // namespace spoonbot
