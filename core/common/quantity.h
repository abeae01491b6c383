#pragma once
// The four quantities of a joint motion, in chart and derivative order: the one enum the
// limit checks, the metrics, the charts and the exports share.

namespace spoonbot {

enum class Quantity { Position = 0, Velocity, Acceleration, Jerk };
inline constexpr int kQuantityCount = 4;

//! "position", "velocity", "acceleration", "jerk"
const char *quantityName(Quantity quantity);
//! "deg", "deg/s", "deg/s^2", "deg/s^3"
const char *unitOf(Quantity quantity);

} // namespace spoonbot
