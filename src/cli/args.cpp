#include "cli/args.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace analogies::cli {

bool parseWholes(const std::string& text, char separator, size_t count, std::vector<long>& values) {
    values.clear();
    size_t at = 0;
    for (size_t i = 0; i < count; ++i) {
        const size_t end = i + 1 < count ? text.find(separator, at) : text.size();
        long v = 0;
        if (end == std::string::npos || !parseWhole(text.substr(at, end - at), v)) return false;
        values.push_back(v);
        at = end + 1;
    }
    return true;
}

ArgParser::ArgParser(std::string usage, std::string summary)
    : usage_(std::move(usage)), summary_(std::move(summary)) {
    flag("--help", "show this help");
}

ArgParser& ArgParser::option(const std::string& name, const std::string& value_name, const std::string& help) {
    order_.push_back(name);
    specs_[name] = {value_name, help};
    return *this;
}

ArgParser& ArgParser::file(const std::string& name, const std::string& value_name, const std::string& help, Dash dash) {
    option(name, value_name, help);
    specs_[name].file = true;
    specs_[name].dash = dash;
    return *this;
}

ArgParser& ArgParser::repeatable(const std::string& name, const std::string& value_name, const std::string& help) {
    option(name, value_name, help);
    specs_[name].repeatable = true;
    return *this;
}

bool ArgParser::parse(const std::vector<std::string>& tokens) {
    for (size_t i = 0; i < tokens.size(); ++i) {
        const size_t equals = tokens[i].rfind("--", 0) == 0 ? tokens[i].find('=') : std::string::npos;
        const std::string token = tokens[i].substr(0, equals);
        const auto spec = specs_.find(token);
        if (spec == specs_.end()) throw UsageError("unknown option '" + token + "' (see --help)");
        if (values_.count(token) && !spec->second.repeatable) throw UsageError("option " + token + " given twice");
        if (spec->second.value_name.empty()) {
            if (equals != std::string::npos) throw UsageError("option " + token + " takes no value, got '" + tokens[i] + "'");
            values_[token] = "";
            continue;
        }
        if (equals == std::string::npos && i + 1 >= tokens.size())
            throw UsageError("option " + token + " needs a value: " + spec->second.value_name);
        const std::string value = equals != std::string::npos ? tokens[i].substr(equals + 1) : tokens[++i];
        if (spec->second.file && spec->second.dash == Dash::Refused && value == "-")
            throw UsageError(token + " -: this option takes no standard input or output, only a file (a file named - "
                                     "is ./-)");
        values_[token] = value;
        all_values_[token].push_back(value);
    }
    if (!has("--help")) return true;
    std::printf("%s", help().c_str());
    return false;
}

std::string ArgParser::help() const {
    std::ostringstream out;
    out << "usage: " << usage_ << "\n\n" << summary_ << "\n\noptions:\n";
    for (const std::string& name : order_) {
        const Spec& s = specs_.at(name);
        std::string left = "  " + name + (s.value_name.empty() ? "" : " " + s.value_name);
        if (left.size() < 28) left.resize(28, ' ');
        else left += "\n" + std::string(28, ' ');
        out << left << s.help << "\n";
    }
    return out.str();
}

bool ArgParser::has(const std::string& name) const { return values_.count(name) > 0; }

std::string ArgParser::text(const std::string& name, const std::string& fallback) const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
}

std::vector<std::string> ArgParser::texts(const std::string& name) const {
    const auto it = all_values_.find(name);
    return it == all_values_.end() ? std::vector<std::string>{} : it->second;
}

std::string ArgParser::required(const std::string& name) const {
    if (!has(name)) throw UsageError("missing " + name + " " + specs_.at(name).value_name + " (see --help)");
    if (text(name).empty()) throw UsageError(name + " needs a " + specs_.at(name).value_name + ", got an empty one");
    return text(name);
}

double ArgParser::number(const std::string& name, double fallback, double min, double max) const {
    if (!has(name)) return fallback;
    const std::string& s = values_.at(name);
    double v = 0.0;
    if (!parseDecimal(s, v) || v < min || v > max)
        throw UsageError(name + " must be a number in [" + formatNumber(min) + ", " + formatNumber(max) +
                         "], got '" + s + "'");
    return v;
}

int ArgParser::integer(const std::string& name, int fallback, int min, int max) const {
    if (!has(name)) return fallback;
    const std::string& s = values_.at(name);
    long v = 0;
    if (!parseWhole(s, v) || v < min || v > max)
        throw UsageError(name + " must be a whole number in [" + std::to_string(min) + ", " + std::to_string(max) +
                         "], got '" + s + "'");
    return static_cast<int>(v);
}

std::string ArgParser::choice(const std::string& name, const std::vector<std::string>& choices) const {
    if (!has(name)) return choices.front();
    const std::string& s = values_.at(name);
    std::string list;
    for (const std::string& c : choices) {
        if (c == s) return s;
        list += (list.empty() ? "" : "|") + c;
    }
    throw UsageError(name + " must be one of " + list + ", got '" + s + "'");
}

void parseSize(const std::string& option, const std::string& text, int& width, int& height) {
    std::vector<long> sides;
    if (!parseWholes(text, 'x', 2, sides) || sides[0] < 8 || sides[1] < 8 || sides[0] > 8192 || sides[1] > 8192)
        throw UsageError(option + " must be WIDTHxHEIGHT with each side in [8, 8192], got '" + text + "'");
    width = static_cast<int>(sides[0]);
    height = static_cast<int>(sides[1]);
}

}  // namespace analogies::cli
