#include "compare/comparisoncurve.h"

namespace spoonbot {

const char *unitOf(CurveQuantity quantity)
{
    switch (quantity) {
    case CurveQuantity::Position: return "deg";
    case CurveQuantity::Velocity: return "deg/s";
    case CurveQuantity::Acceleration: return "deg/s^2";
    case CurveQuantity::Jerk: return "deg/s^3";
    }
    return "";
}

const char *curveQuantityName(CurveQuantity quantity)
{
    switch (quantity) {
    case CurveQuantity::Position: return "position";
    case CurveQuantity::Velocity: return "velocity";
    case CurveQuantity::Acceleration: return "acceleration";
    case CurveQuantity::Jerk: return "jerk";
    }
    return "";
}

} // namespace spoonbot
