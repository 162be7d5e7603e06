#include "engine/number_text.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace analogies {

std::string formatNumber(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

bool parseDecimal(const std::string& text, double& value) {
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value, std::chars_format::general);
    return error == std::errc() && stop == end && std::isfinite(value);
}

bool parseWhole(const std::string& text, long& value) {
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value, 10);
    return error == std::errc() && stop == end;
}

}  // namespace analogies
