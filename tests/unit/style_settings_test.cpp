// style.ini: every key read, malformed lines named by file and line, the command line's
// precedence left to the caller (absent keys leave parameters as they are).
#include <gtest/gtest.h>

#include "io/image_io.hpp"
#include "style/style_settings.hpp"

namespace analogies {
namespace {

TEST(StyleSettings, ReadsEveryKeyAndIgnoresComments) {
    const StyleSettings s = parseStyleSettings(
        "# a comment\n\ndescription = oil, thick strokes  \nkappa = 4.5\ncolor = luminance\nremap = off\n"
        "levels = 3\nexample_scale = 2\neps1 = 0.2 # trailing comment\neps2 = 0.9\ntau = 8\nmotion_n = 3\nlabels = 5\n"
        "structure = on\nmotion = full\nann_eps = 1.5\ncuts = off\n",
        "style.ini");
    EXPECT_EQ(s.description, "oil, thick strokes");
    TemporalParams p;
    applyStyleSettings(s, p);
    EXPECT_FLOAT_EQ(p.analogy.kappa, 4.5f);
    EXPECT_EQ(p.analogy.color, ColorMode::Luminance);
    EXPECT_FALSE(p.analogy.remap_luminance);
    EXPECT_EQ(p.analogy.levels, 3);
    EXPECT_FLOAT_EQ(p.analogy.example_scale, 2.0f);
    EXPECT_FLOAT_EQ(p.coherence.eps1, 0.2f);
    EXPECT_FLOAT_EQ(p.coherence.eps2, 0.9f);
    EXPECT_FLOAT_EQ(p.coherence.tau, 8.0f);
    EXPECT_EQ(p.coherence.n, 3);
    EXPECT_EQ(p.label_classes, 5);
    EXPECT_EQ(p.analogy.structure, StructureMode::On);
    EXPECT_EQ(p.motion_search, MotionSearch::Full);
    EXPECT_FLOAT_EQ(p.analogy.ann_eps, 1.5f);
    EXPECT_FALSE(p.cuts.enabled);
}

TEST(StyleSettings, AByteOrderMarkIsNoPartOfTheFirstKey) {
    EXPECT_EQ(parseStyleSettings("\xEF\xBB\xBFkappa = 3\r\neps2 = 0.9\r\n", "style.ini").value("kappa"), 3.0);
}

TEST(StyleSettings, AbsentKeysKeepTheParameters) {
    TemporalParams params;
    params.analogy.kappa = 7.0f;
    applyStyleSettings(parseStyleSettings("eps2 = 0.95\n", "style.ini"), params);
    EXPECT_FLOAT_EQ(params.analogy.kappa, 7.0f);
    EXPECT_FLOAT_EQ(params.coherence.eps2, 0.95f);
    EXPECT_FLOAT_EQ(params.coherence.eps1, CoherenceThresholds().eps1);
}

TEST(StyleSettings, SavedSettingsReadBackAsTheyWere) {
    TemporalParams params;
    params.analogy.kappa = 3.25f;
    params.analogy.color = ColorMode::Luminance;
    params.coherence.eps1 = 0.15f;
    params.coherence.n = 7;
    params.analogy.structure = StructureMode::Flat;
    params.motion_search = MotionSearch::Full;
    params.analogy.ann_eps = 0.5f;
    StyleSettings style;
    style.description = "tuned";
    style.set("labels", 4);
    const StyleSettings saved = settingsFrom(params, style);
    TemporalParams read;
    applyStyleSettings(parseStyleSettings(formatStyleSettings(saved), "style.ini"), read);
    EXPECT_FLOAT_EQ(read.analogy.kappa, 3.25f);
    EXPECT_EQ(read.analogy.color, ColorMode::Luminance);
    EXPECT_FLOAT_EQ(read.coherence.eps1, 0.15f);
    EXPECT_EQ(read.coherence.n, 7);
    EXPECT_EQ(read.analogy.structure, StructureMode::Flat);
    EXPECT_EQ(read.motion_search, MotionSearch::Full);
    EXPECT_FLOAT_EQ(read.analogy.ann_eps, 0.5f);
    EXPECT_EQ(read.label_classes, 4);  // what A is, from the style
    EXPECT_EQ(parseStyleSettings(formatStyleSettings(saved), "style.ini").description, "tuned");
}

// Each malformed file gives one line that names the file, the line and the problem.
TEST(StyleSettings, MalformedLinesAreNamed) {
    const std::pair<const char*, const char*> cases[] = {
        {"kappa = 2\nnot a setting\n", "style.ini:2: expected 'key = value'"},
        {"kappa = lots\n", "style.ini:1: kappa must be a number in [0, 100], got 'lots'"},
        {"\n\nkappa = -1\n", "style.ini:3: kappa must be a number in [0, 100], got '-1'"},
        {"colour = style\n", "style.ini:1: unknown key 'colour'"},
        {"color = sepia\n", "style.ini:1: color must be one of style|luminance"},
        {"remap = yes\n", "style.ini:1: remap must be one of off|on"},
        {"motion_n = 4\n", "style.ini:1: motion_n must be an odd whole number in [1, 9], got '4'"},
        {"levels = 2.5\n", "style.ini:1: levels must be a whole number"},
        {"eps1 = 0.9\neps2 = 0.5\n", "style.ini: eps1 must not exceed eps2, got eps1 0.9 > eps2 0.5"},
        {"eps1 = 0.9\n", "style.ini: eps1 must not exceed eps2, got eps1 0.9 > eps2 0.8"},  // over the default
        {"tau = nan\n", "style.ini:1: tau must be a number"},
        {"kappa = 1\n\nkappa = 2\n", "style.ini:3: kappa is set twice (first on line 1)"},
    };
    for (const auto& [text, message] : cases) {
        try {
            parseStyleSettings(text, "style.ini");
            ADD_FAILURE() << "accepted: " << text;
        } catch (const IoError& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace analogies
