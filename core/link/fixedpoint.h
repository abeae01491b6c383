#pragma once
// Joint angles on the wire: int16 hundredths of a degree. No Qt.

#include <cmath>
#include <cstdint>

namespace spoonbot {

inline constexpr double kCdegPerDeg = 100.0;

//! True when `deg` rounds to a representable int16 [0.01 deg].
inline bool fitsCdeg(double deg)
{
    const double cdeg = std::round(deg * kCdegPerDeg);
    return cdeg >= INT16_MIN && cdeg <= INT16_MAX;
}

//! Nearest wire value of `deg` [0.01 deg]; `deg` must satisfy fitsCdeg.
inline std::int16_t toCdeg(double deg)
{
    return static_cast<std::int16_t>(std::lround(deg * kCdegPerDeg));
}

inline double fromCdeg(std::int16_t cdeg)
{
    return cdeg / kCdegPerDeg;
}

} // namespace spoonbot
