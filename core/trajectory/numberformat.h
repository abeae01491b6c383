#pragma once
// Short, locale-free number text for error and violation messages ("37.005", "1e-09").

#include <cstdio>
#include <string>

namespace spoonbot {

inline std::string formatNumber(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

} // namespace spoonbot
