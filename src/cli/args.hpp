// A small declarative command-line parser: each subcommand declares its options, then reads them
// with range checks whose errors say the allowed range.
#pragma once
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/number_text.hpp"
#include "io/usage_error.hpp"

namespace analogies::cli {

// formatNumber, parseDecimal, parseWhole: engine/number_text.hpp, the one syntax of numbers.
// Whole numbers separated by `separator` ("320x240", "0,0,64,48"), `count` of them.
bool parseWholes(const std::string& text, char separator, size_t count, std::vector<long>& values);

// What `-` means as the value of an option that names a file.
enum class Dash {
    Refused,  // no stream here: refused in one line (a file named - is ./-)
    Stdio,    // standard input for a file read, standard output for a file written
};

class ArgParser {
public:
    ArgParser(std::string usage, std::string summary);

    // An option with a value (`--name VALUE` or `--name=VALUE`); `value_name` empty declares a
    // flag without one.
    ArgParser& option(const std::string& name, const std::string& value_name, const std::string& help);
    ArgParser& flag(const std::string& name, const std::string& help) { return option(name, "", help); }
    // An option whose value names a file (or folder, or device), and what `-` is for it.
    ArgParser& file(const std::string& name, const std::string& value_name, const std::string& help, Dash dash);
    // An option that may be given more than once (texts() has every value, in order).
    ArgParser& repeatable(const std::string& name, const std::string& value_name, const std::string& help);

    // Throws UsageError on unknown options, missing values, options repeated that are not
    // repeatable, and `-` for a file
    // option that refuses it. With --help, prints the help and returns false: the command has
    // nothing more to do.
    bool parse(const std::vector<std::string>& tokens);

    std::string help() const;
    bool has(const std::string& name) const;
    bool declares(const std::string& name) const { return specs_.count(name) > 0; }
    std::string text(const std::string& name, const std::string& fallback = "") const;  // the last value
    std::vector<std::string> texts(const std::string& name) const;
    std::string required(const std::string& name) const;
    double number(const std::string& name, double fallback, double min, double max) const;
    int integer(const std::string& name, int fallback, int min, int max) const;
    // One of `choices`; the first is the default.
    std::string choice(const std::string& name, const std::vector<std::string>& choices) const;

private:
    struct Spec {
        std::string value_name, help;
        bool file = false, repeatable = false;
        Dash dash = Dash::Refused;
    };
    std::string usage_, summary_;
    std::vector<std::string> order_;
    std::map<std::string, Spec> specs_;
    std::map<std::string, std::string> values_;
    std::map<std::string, std::vector<std::string>> all_values_;
};

// "320x240" -> width, height; throws UsageError naming the option.
void parseSize(const std::string& option, const std::string& text, int& width, int& height);

}  // namespace analogies::cli
