// The one syntax of numbers in options and in style.ini, read and written.
#pragma once
#include <string>

namespace analogies {

// A number as a user would type it: 2, 0.5, 1e+06.
std::string formatNumber(double v);
// Decimal, an optional minus sign, fraction and exponent (2, -0.5, 1e+06); no hex, no spaces
// before or after, no inf or nan. False for anything else.
bool parseDecimal(const std::string& text, double& value);
// A whole number in that syntax (digits, an optional minus sign).
bool parseWhole(const std::string& text, long& value);

}  // namespace analogies
