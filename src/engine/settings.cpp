#include "engine/settings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "engine/content_hash.hpp"

namespace analogies {
namespace {

template <typename T>
double toValue(T v) {
    if constexpr (std::is_enum_v<T>)
        return static_cast<int>(v);
    else
        return static_cast<double>(v);
}

template <typename T>
T fromValue(double v) {
    if constexpr (std::is_enum_v<T>)
        return static_cast<T>(static_cast<int>(v));
    else if constexpr (std::is_same_v<T, bool>)
        return v != 0.0;
    else
        return static_cast<T>(v);
}

// Accessors of a member of TemporalParams, and of a member of one of its parts.
template <auto Field>
double getTop(const TemporalParams& p) {
    return toValue(p.*Field);
}
template <auto Field>
void setTop(TemporalParams& p, double v) {
    p.*Field = fromValue<std::decay_t<decltype(p.*Field)>>(v);
}
template <auto Part, auto Field>
double getPart(const TemporalParams& p) {
    return toValue(p.*Part.*Field);
}
template <auto Part, auto Field>
void setPart(TemporalParams& p, double v) {
    p.*Part.*Field = fromValue<std::decay_t<decltype(p.*Part.*Field)>>(v);
}

constexpr auto kAnalogy = &TemporalParams::analogy;
constexpr auto kCoherence = &TemporalParams::coherence;
constexpr auto kCuts = &TemporalParams::cuts;
using S = SettingScope;
using E = SettingEffect;
using R = SettingRole;
const std::vector<std::string_view> kOnOff = {"off", "on"};

// One entry is its name and help, then its scope, effect, role, range, choices and window control,
// then its member.
// clang-format off
const std::vector<Setting> kTable = {
    {"kappa", "coherence bias; 0 for filters like blur",
     S::Stills, E::NextFrame, R::Look, 0, 100, 0, {}, 15,
     getPart<kAnalogy, &AnalogyParams::kappa>, setPart<kAnalogy, &AnalogyParams::kappa>},
    {"color", "output colour: all from A' (style), or Y from A' and I/Q from B (luminance)",
     S::Stills, E::NextFrame, R::Look, 0, 0, 0, {"style", "luminance"}, 0,
     getPart<kAnalogy, &AnalogyParams::color>, setPart<kAnalogy, &AnalogyParams::color>},
    {"remap", "match A's luminance statistics to B's (off for label maps)",
     S::Stills, E::NewShot, R::Look, 0, 0, 0, kOnOff, 0,
     getPart<kAnalogy, &AnalogyParams::remap_luminance>, setPart<kAnalogy, &AnalogyParams::remap_luminance>},
    {"structure", "carry B's fine structure (faces, thin lines) into B': local tone, B's shapes weighted up, kappa "
                  "falling at B's edges; flat: B's faint texture (grain, grass) smoothed away first, for paintings "
                  "of flat tones (off: the paper's method; most bundled styles turn it on)",
     S::Stills, E::NewModel, R::Look, 0, 0, 0, {"off", "on", "flat"}, 1,
     getPart<kAnalogy, &AnalogyParams::structure>, setPart<kAnalogy, &AnalogyParams::structure>},
    {"levels", "pyramid levels; 0: as many as keep the coarsest short side >= 24 px",
     S::Stills, E::NewModel, R::Look, 0, kMaxLevels, 1, {}, kMaxLevels,
     getPart<kAnalogy, &AnalogyParams::levels>, setPart<kAnalogy, &AnalogyParams::levels>},
    {"example_scale", "working size: A's long side at most this times the target's",
     S::Stills, E::NewShot, R::Look, 0.25, 4, 0, {}, 0,
     getPart<kAnalogy, &AnalogyParams::example_scale>, setPart<kAnalogy, &AnalogyParams::example_scale>},
    {"pca", "dimensions the ANN index searches in",
     S::Stills, E::NewModel, R::Run, 4, 55, 1, {}, 0,
     getPart<kAnalogy, &AnalogyParams::pca_dims>, setPart<kAnalogy, &AnalogyParams::pca_dims>},
    {"ann_eps", "ANN approximation: matches within (1 + X) of the nearest",
     S::Stills, E::NewModel, R::Run, 0, 10, 0, {}, 0,
     getPart<kAnalogy, &AnalogyParams::ann_eps>, setPart<kAnalogy, &AnalogyParams::ann_eps>},
    {"ann_leaves", "leaves the ANN search reads at most per pixel; 0: no limit",
     S::Stills, E::NewModel, R::Run, 0, 1000000, 1, {}, 0,
     getPart<kAnalogy, &AnalogyParams::ann_leaves>, setPart<kAnalogy, &AnalogyParams::ann_leaves>},
    {"finest_candidate", "the global candidate of the finest level's full and shortcut searches: the ANN walk, or the "
                         "coarser level's match upsampled (no walk; a shot's first frame keeps the walk)",
     S::Video, E::NextFrame, R::Run, 0, 0, 0, {"ann", "coarser"}, 0,
     getPart<kAnalogy, &AnalogyParams::finest_candidate>, setPart<kAnalogy, &AnalogyParams::finest_candidate>},
    {"eps1", "coh below this searches everything",
     S::Video, E::NextFrame, R::Look, 0, 1.01, 0, {}, 1.01,
     getPart<kCoherence, &CoherenceThresholds::eps1>, setPart<kCoherence, &CoherenceThresholds::eps1>},
    {"eps2", "coh from this up copies the previous match (at least eps1)",
     S::Video, E::NextFrame, R::Look, 0, 1.01, 0, {}, 1.01,
     getPart<kCoherence, &CoherenceThresholds::eps2>, setPart<kCoherence, &CoherenceThresholds::eps2>},
    {"tau", "luminance change still counted as unchanged",
     S::Video, E::NextFrame, R::Look, 0, 255, 0, {}, 40,
     getPart<kCoherence, &CoherenceThresholds::tau>, setPart<kCoherence, &CoherenceThresholds::tau>},
    {"coh_slack", "change of a neighbour's position relative to a pixel still counted as kept, in px (0: the "
                  "paper's exact rule)",
     S::Video, E::NextFrame, R::Look, 0, 2, 1, {}, 2,
     getPart<kCoherence, &CoherenceThresholds::slack_px>, setPart<kCoherence, &CoherenceThresholds::slack_px>},
    {"motion_n", "motion and coh neighbourhood; the motion search window is 6N+1 px wide",
     S::Video, E::NextFrame, R::Look, 1, 9, 2, {}, 9,
     getPart<kCoherence, &CoherenceThresholds::n>, setPart<kCoherence, &CoherenceThresholds::n>},
    {"motion_smoothness", "grey levels a pixel of displacement costs the motion search, so that only a clearly "
                          "better match moves (0: the paper's plain MAD; about 0.5 for a noisy camera: its still "
                          "background is copied instead of searched again each frame)",
     S::Video, E::NextFrame, R::Run, 0, 4, 0, {}, 2,
     getTop<&TemporalParams::motion_smoothness>, setTop<&TemporalParams::motion_smoothness>},
    {"motion", "motion search: the whole window at every level (the paper's), or the coarsest level's window and "
               "finer levels near the coarser motion",
     S::Video, E::NextFrame, R::Run, 0, 0, 0, {"full", "coarse-to-fine"}, 1,
     getTop<&TemporalParams::motion_search>, setTop<&TemporalParams::motion_search>},
    {"cuts", "auto: a shot cut found in the frames starts a new shot, as a reset does; off: only a new size does",
     S::Video, E::NextFrame, R::Run, 0, 0, 0, {"off", "auto"}, 0,
     getPart<kCuts, &CutParams::enabled>, setPart<kCuts, &CutParams::enabled>},
    {"cut_threshold", "a cut: a frame this many times as far from the one before as the clip's recent frames are "
                      "(higher finds fewer)",
     S::Video, E::NextFrame, R::Run, 1.5, 100, 0, {}, 0,
     getPart<kCuts, &CutParams::threshold>, setPart<kCuts, &CutParams::threshold>},
    {"labels", "A is a label map of this many classes, and so must every B be (texture by numbers)",
     S::StyleFile, E::NewShot, R::Look, 2, 16, 1, {}, 0,
     getTop<&TemporalParams::label_classes>, setTop<&TemporalParams::label_classes>},
};
// clang-format on

// Pairs of settings where the first must not exceed the second.
struct OrderRule {
    std::string_view lower, upper;
};
const OrderRule kOrderRules[] = {{"eps1", "eps2"}};

std::string joined(const std::vector<std::string_view>& words) {
    std::string out;
    for (std::string_view w : words) out += (out.empty() ? "" : "|") + std::string(w);
    return out;
}

}  // namespace

std::string Setting::option() const {
    std::string flag = "--" + std::string(key);
    std::replace(flag.begin(), flag.end(), '_', '-');
    return flag;
}

std::string Setting::valueName() const {
    if (!choices.empty()) return joined(choices);
    return step > 0 ? "N" : "X";
}

std::string Setting::helpText() const {
    const std::string range =
        choices.empty() ? std::string(step == 2 ? "odd, " : "") + format(min) + "-" + format(max) + ", " : "";
    return std::string(help) + " (" + range + "default " + format(get(TemporalParams())) + ")";
}

double Setting::parse(const std::string& text, const std::string& name) const {
    if (!choices.empty()) {
        const auto found = std::find(choices.begin(), choices.end(), text);
        if (found == choices.end())
            throw std::invalid_argument(name + " must be one of " + joined(choices) + ", got '" + text + "'");
        return static_cast<double>(found - choices.begin());
    }
    const std::string range = "[" + formatNumber(min) + ", " + formatNumber(max) + "]";
    const char* kind = step == 2 ? "an odd whole number" : step == 1 ? "a whole number" : "a number";
    double v = 0.0;
    long whole = 0;
    const bool read = step > 0 ? parseWhole(text, whole) : parseDecimal(text, v);
    if (step > 0) v = static_cast<double>(whole);
    if (!read || v < min || v > max || (step == 2 && whole % 2 == 0))
        throw std::invalid_argument(name + " must be " + kind + " in " + range + ", got '" + text + "'");
    return v;
}

std::string Setting::format(double value) const {
    if (!choices.empty()) return std::string(choices.at(static_cast<size_t>(value)));
    if (step > 0) return std::to_string(std::lround(value));  // not 1e+06, which a whole number is not read as
    return formatNumber(value);
}

const std::vector<Setting>& settingsTable() { return kTable; }

const Setting* findSetting(std::string_view key) {
    for (const Setting& s : kTable)
        if (s.key == key) return &s;
    return nullptr;
}

const Setting& setting(std::string_view key) {
    if (const Setting* s = findSetting(key)) return *s;
    throw std::logic_error("no setting '" + std::string(key) + "'");
}

std::string brokenRule(const TemporalParams& params) {
    for (const OrderRule& rule : kOrderRules) {
        const double lower = setting(rule.lower).get(params), upper = setting(rule.upper).get(params);
        if (lower > upper)
            return std::string(rule.lower) + " must not exceed " + std::string(rule.upper) + ", got " +
                   std::string(rule.lower) + " " + formatNumber(lower) + " > " + std::string(rule.upper) + " " +
                   formatNumber(upper);
    }
    return "";
}

void keepRules(TemporalParams& params, std::string_view changed) {
    for (const OrderRule& rule : kOrderRules) {
        const Setting &lower = setting(rule.lower), &upper = setting(rule.upper);
        if (lower.get(params) <= upper.get(params)) continue;
        if (changed == rule.upper)
            lower.set(params, upper.get(params));
        else
            upper.set(params, lower.get(params));
    }
}

bool differAt(const TemporalParams& a, const TemporalParams& b, SettingEffect effect) {
    for (const Setting& s : kTable)
        if (s.effect >= effect && s.get(a) != s.get(b)) return true;
    return false;
}

uint64_t modelSettingsDigest(const TemporalParams& params) {
    ContentHash hash;
    for (const Setting& s : kTable) {
        if (s.effect != SettingEffect::NewModel) continue;
        const double v = s.get(params);
        hash.add(s.key.data(), s.key.size());
        hash.add(&v, sizeof v);
    }
    return hash.value();
}

}  // namespace analogies
