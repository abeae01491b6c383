#pragma once
// Numbers in error messages: short when possible, exact when needed. No Qt.

#include <string>

namespace spoonbot {

//! Shortest text that reads back as the same double: "461.5", "-3", "0.1", "nan", "inf".
//! With maxDigits < 17, computed values lose their round-off: formatNumber(120.00000000000001, 9)
//! is "120".
std::string formatNumber(double value, int maxDigits = 17);

} // namespace spoonbot
