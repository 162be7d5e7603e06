// Every synthesis setting a user can give, described once: its name, range, help and what a
// change of it restarts. The command line's options, style.ini's keys, the window's controls,
// "save these settings" and the style model's key are all read from this table, so a new
// setting is one entry here and the code that uses its value.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/number_text.hpp"
#include "engine/temporal_synthesizer.hpp"

namespace analogies {

// What a change of the setting restarts; each effect includes the ones above it.
enum class SettingEffect {
    NextFrame,  // taken from the next frame; the temporal state is kept
    NewShot,    // the next frame starts a new shot (the luminance remap is fitted again)
    NewModel,   // the style model is another one: built again, or found under its key
};

// Where a user can give it.
enum class SettingScope {
    Stills,     // every command that synthesises, stills included (AnalogyParams)
    Video,      // the commands that synthesise frames in time
    StyleFile,  // style.ini only: what the style's A is, not a choice made per run
};

// What the setting is a choice of.
enum class SettingRole {
    Look,    // what the output looks like: the style's to set
    Run,     // the run's: how hard the search works, how the footage's shots are found; a switch
             // of style keeps the command line's value where the new style's style.ini does not set it
};

struct Setting {
    std::string_view key;   // style.ini's key; the option is --key with '-' for '_'
    std::string_view help;  // without the range and the default, which are added from the entry
    SettingScope scope;
    SettingEffect effect;
    SettingRole role;
    // A number in [min, max], whole where `step` is 1 and odd where it is 2 (0: any number);
    // or, where `choices` is not empty, one of its words, its value the word's index.
    double min, max, step;
    std::vector<std::string_view> choices;
    double control_max;  // the window's control reaches this far (0: no control in the window)
    double (*get)(const TemporalParams&);
    void (*set)(TemporalParams&, double);

    std::string option() const;     // "--coh-slack"
    std::string valueName() const;  // "E", "N", or the choices, "full|coarse-to-fine"
    std::string helpText() const;   // help, range and default, for --help
    // The value of `text`, or std::invalid_argument "NAME must be ..., got 'TEXT'".
    double parse(const std::string& text, const std::string& name) const;
    std::string format(double value) const;  // as parse reads it back
};

const std::vector<Setting>& settingsTable();
// The entry of `key`, or null.
const Setting* findSetting(std::string_view key);
// The entry of `key`; a key that is not in the table is a bug (std::logic_error).
const Setting& setting(std::string_view key);

// Rules between settings, written once: "eps1 must not exceed eps2, got eps1 0.9 > eps2 0.8",
// or "" where every rule holds.
std::string brokenRule(const TemporalParams& params);
// After `changed` was set, moves the other setting of a rule it broke to meet it (the window's
// sliders: the one being dragged wins).
void keepRules(TemporalParams& params, std::string_view changed);

// Whether any setting of `effect` or a stronger one differs.
bool differAt(const TemporalParams& a, const TemporalParams& b, SettingEffect effect);
// One number for the values of every NewModel setting (the style model's key).
uint64_t modelSettingsDigest(const TemporalParams& params);

}  // namespace analogies
