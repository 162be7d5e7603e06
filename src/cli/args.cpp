#include "cli/args.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace analogies::cli {

std::string formatNumber(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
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

bool ArgParser::parse(const std::vector<std::string>& tokens) {
    for (size_t i = 0; i < tokens.size(); ++i) {
        const std::string& token = tokens[i];
        const auto spec = specs_.find(token);
        if (spec == specs_.end()) throw UsageError("unknown option '" + token + "' (see --help)");
        if (values_.count(token)) throw UsageError("option " + token + " given twice");
        if (spec->second.value_name.empty()) {
            values_[token] = "";
            continue;
        }
        if (i + 1 >= tokens.size()) throw UsageError("option " + token + " needs a value: " + spec->second.value_name);
        values_[token] = tokens[++i];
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

std::string ArgParser::required(const std::string& name) const {
    if (!has(name)) throw UsageError("missing " + name + " " + specs_.at(name).value_name + " (see --help)");
    if (text(name).empty()) throw UsageError(name + " needs a " + specs_.at(name).value_name + ", got an empty one");
    return text(name);
}

double ArgParser::number(const std::string& name, double fallback, double min, double max) const {
    if (!has(name)) return fallback;
    const std::string& s = values_.at(name);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v) || v < min || v > max)
        throw UsageError(name + " must be a number in [" + formatNumber(min) + ", " + formatNumber(max) +
                         "], got '" + s + "'");
    return v;
}

int ArgParser::integer(const std::string& name, int fallback, int min, int max) const {
    if (!has(name)) return fallback;
    const std::string& s = values_.at(name);
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v < min || v > max)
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
    char* end = nullptr;
    const long w = std::strtol(text.c_str(), &end, 10);
    long h = 0;
    bool ok = end != text.c_str() && *end == 'x';
    if (ok) {
        const char* rest = end + 1;
        h = std::strtol(rest, &end, 10);
        ok = end != rest && *end == '\0';
    }
    if (!ok || w < 8 || h < 8 || w > 8192 || h > 8192)
        throw UsageError(option + " must be WIDTHxHEIGHT with each side in [8, 8192], got '" + text + "'");
    width = static_cast<int>(w);
    height = static_cast<int>(h);
}

}  // namespace analogies::cli
