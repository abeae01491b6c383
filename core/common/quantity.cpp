#include "common/quantity.h"

namespace spoonbot {

const char *quantityName(Quantity quantity)
{
    switch (quantity) {
    case Quantity::Position: return "position";
    case Quantity::Velocity: return "velocity";
    case Quantity::Acceleration: return "acceleration";
    case Quantity::Jerk: return "jerk";
    }
    return "unknown";
}

const char *unitOf(Quantity quantity)
{
    switch (quantity) {
    case Quantity::Position: return "deg";
    case Quantity::Velocity: return "deg/s";
    case Quantity::Acceleration: return "deg/s^2";
    case Quantity::Jerk: return "deg/s^3";
    }
    return "";
}

} // namespace spoonbot
