#include "common/numberformat.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace spoonbot {

std::string formatNumber(double value, int maxDigits)
{
    char text[32];
    for (int digits = 6; digits <= maxDigits; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, value);
        if (!std::isfinite(value) || std::strtod(text, nullptr) == value)
            break;
    }
    return text;
}

} // namespace spoonbot
