// The settings table: each entry reads back what it writes, a change of it restarts what its
// effect says (the style model's key included), and the rules between settings hold.
#include <gtest/gtest.h>

#include "engine/settings.hpp"
#include "engine/style_model.hpp"
#include "engine/style_model_store.hpp"

namespace analogies {
namespace {

// A value of `setting` other than its default, within its range.
double anotherValue(const Setting& setting) {
    const double v = setting.get(TemporalParams());
    if (!setting.choices.empty()) return v == 0 ? 1 : 0;
    if (v < setting.min) return setting.min;  // labels: 0, none, is no value a user gives
    if (setting.step > 0 && v + setting.step <= setting.max) return v + setting.step;
    return v == setting.max ? setting.min : setting.max;
}

TEST(Settings, EachReadsBackWhatItWrites) {
    for (const Setting& setting : settingsTable()) {
        TemporalParams params;
        const double value = anotherValue(setting);
        setting.set(params, value);
        EXPECT_FLOAT_EQ(setting.get(params), value) << setting.key;  // a float member holds it to 7 digits
        EXPECT_FLOAT_EQ(setting.parse(setting.format(setting.get(params)), setting.option()), value) << setting.key;
        EXPECT_TRUE(setting.get(params) != setting.get(TemporalParams())) << setting.key << " sets nothing";
    }
}

TEST(Settings, EachSetsItsOwnMember) {  // no two entries write the same member
    for (const Setting& changed : settingsTable()) {
        TemporalParams params;
        changed.set(params, anotherValue(changed));
        for (const Setting& other : settingsTable())
            if (&other != &changed) {
                EXPECT_EQ(other.get(params), other.get(TemporalParams())) << changed.key << " moved " << other.key;
            }
    }
}

TEST(Settings, AChangeRestartsWhatItsEffectSays) {
    const cv::Size example(400, 300), target(320, 240);
    const StyleModelKey defaults = styleModelKey(7, example, target, TemporalParams().analogy);
    for (const Setting& setting : settingsTable()) {
        TemporalParams params;
        setting.set(params, anotherValue(setting));
        EXPECT_EQ(differAt(params, TemporalParams(), SettingEffect::NewShot), setting.effect >= SettingEffect::NewShot)
            << setting.key;
        const bool new_key = styleModelKey(7, example, target, params.analogy) != defaults;
        if (setting.effect == SettingEffect::NewModel) {
            EXPECT_TRUE(new_key) << setting.key;
        } else if (setting.effect == SettingEffect::NextFrame) {
            EXPECT_FALSE(new_key) << setting.key;
        }
    }
}

TEST(Settings, TheAutomaticLevelsAndTheirCountGiveOneModel) {
    TemporalParams counted;
    counted.analogy.levels = levelsFor({320, 240}, counted.analogy);
    EXPECT_EQ(styleModelKey(7, {400, 300}, {320, 240}, counted.analogy),
              styleModelKey(7, {400, 300}, {320, 240}, TemporalParams().analogy));
}

TEST(Settings, ValuesOutsideTheirRangeAreRefusedByName) {
    const std::pair<const char*, const char*> cases[] = {{"eps2", "2"},      {"motion_n", "4"}, {"levels", "2.5"},
                                                         {"motion", "fast"}, {"kappa", "nan"},  {"tau", " 3"}};
    for (const auto& [key, text] : cases) {
        try {
            setting(key).parse(text, setting(key).option());
            ADD_FAILURE() << key << " took '" << text << "'";
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(std::string(e.what()).rfind(setting(key).option() + " must be ", 0), 0u) << e.what();
        }
    }
}

TEST(Settings, TheRuleBetweenThresholdsIsKept) {
    TemporalParams params;
    EXPECT_EQ(brokenRule(params), "");
    params.coherence.eps1 = 0.9f;
    EXPECT_EQ(brokenRule(params), "eps1 must not exceed eps2, got eps1 0.9 > eps2 0.8");
    keepRules(params, "eps1");  // the one just set wins
    EXPECT_FLOAT_EQ(params.coherence.eps2, 0.9f);
    params.coherence.eps2 = 0.5f;
    keepRules(params, "eps2");
    EXPECT_FLOAT_EQ(params.coherence.eps1, 0.5f);
    EXPECT_EQ(brokenRule(params), "");
}

TEST(Settings, HelpSaysTheRangeAndTheDefault) {
    EXPECT_NE(setting("eps2").helpText().find("(0-1.01, default 0.8)"), std::string::npos)
        << setting("eps2").helpText();
    EXPECT_NE(setting("motion").helpText().find("(default coarse-to-fine)"), std::string::npos);
    EXPECT_EQ(setting("coh_slack").option(), "--coh-slack");
    EXPECT_EQ(setting("motion").valueName(), "full|coarse-to-fine");
}

}  // namespace
}  // namespace analogies
