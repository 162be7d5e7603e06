// The live window's controller without a window: what its controls, keys and drops do to the
// pipeline, the gallery and the style folders.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "engine/settings.hpp"
#include "io/image_io.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"
#include "ui/live_controller.hpp"

namespace analogies {
namespace {

namespace fs = std::filesystem;
const std::string kStyles = std::string(ANALOGIES_SOURCE_DIR) + "/styles";

class Controller : public test::TempFolderTest {
protected:
    void SetUp() override {
        TempFolderTest::SetUp();
        // A gallery of two bundled styles, copied: saving settings writes into them.
        fs::create_directories(path("styles"));
        for (const char* name : {"oil", "watercolour"})
            fs::copy(kStyles + "/" + name, path("styles/") + name, fs::copy_options::recursive);
        SourceSpec source;
        source.file = std::string(ANALOGIES_SOURCE_DIR) + "/recordings/demo.mp4";
        source.paced = false;
        const test::StyleImages style = test::bundledStyle();
        pipeline = std::make_unique<LivePipeline>(source, style.a, style.a_prime, TemporalParams{},
                                                  PipelineOptions{{64, 48}, true});
        options.styles_root = path("styles");
        options.made_styles_root = path("made");
        options.keyframes_dir = path("keyframes");
        options.a_path = kStyles + "/oil/A.png";
        options.a_prime_path = kStyles + "/oil/Ap.png";
    }

    // sync() until `done` holds (asked once after each), 60 s at most (a style made from a painting takes about a
    // second).
    template <typename Done>
    bool syncUntil(ui::LiveController& controller, Done done) {
        for (int i = 0; i < 6000; ++i) {
            controller.sync();
            if (done()) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return false;
    }

    std::unique_ptr<LivePipeline> pipeline;
    ui::ControllerOptions options;
};

std::string readText(const std::string& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST_F(Controller, TheGalleryHoldsTheStylesUnderTheRootWithTheirThumbnails) {
    ui::LiveController controller(*pipeline, options);
    const ui::UiState& state = controller.state();
    ASSERT_EQ(state.styles.size(), 2u);
    EXPECT_EQ(state.styles[0].folder.name, "oil");
    EXPECT_EQ(state.styles[1].folder.name, "watercolour");
    for (const ui::StyleCard& card : state.styles) {
        EXPECT_FALSE(card.thumbnail.empty());
        EXPECT_EQ(card.texture, 0u) << "a texture is the window's to make";
    }
    EXPECT_EQ(state.style_index, -1) << "started with a pair, not a style folder";
}

TEST_F(Controller, ChoosingAStyleSendsItsSettingsAndSavingWritesEveryOneTheWindowShows) {
    ui::LiveController controller(*pipeline, options);
    ui::UiActions choose;
    choose.choose_style = 1;
    controller.apply(choose);
    ui::UiState& state = controller.state();
    ASSERT_EQ(state.style_index, 1);
    const StyleSettings watercolour = openStyleFolder(path("styles/watercolour")).settings;
    TemporalParams expected;
    applyStyleSettings(watercolour, expected);
    EXPECT_EQ(pipeline->params().coherence.eps2, expected.coherence.eps2);
    EXPECT_EQ(pipeline->params().analogy.kappa, expected.analogy.kappa);

    setting("motion").set(state.params, 0);  // full
    setting("tau").set(state.params, 33);
    ui::UiActions save;
    save.params_changed = save.save_style_settings = true;
    controller.apply(save);
    EXPECT_EQ(pipeline->params().coherence.tau, 33);
    const std::string ini = readText(path("styles/watercolour/style.ini"));
    EXPECT_NE(ini.find("motion = full"), std::string::npos) << ini;
    EXPECT_NE(ini.find("tau = 33"), std::string::npos) << ini;
    for (const Setting& s : settingsTable()) {
        if (s.control_max > 0) {
            EXPECT_NE(ini.find(std::string(s.key) + " = "), std::string::npos) << s.key;
        }
    }
    EXPECT_EQ(readText(path("styles/oil/style.ini")), readText(kStyles + "/oil/style.ini")) << "the other style kept";
}

TEST_F(Controller, ASwitchOfStyleKeepsTheRunsSettingsWhereTheStyleSetsNone) {
    TemporalParams launch;
    launch.analogy.kappa = 3;       // the look: the style's
    launch.coherence.eps2 = 0.99f;  // a look the style leaves out: the default's
    launch.analogy.ann_eps = 0.5f;  // the run's, which watercolour's style.ini does not set
    launch.analogy.pca_dims = 20;   // the run's, which it sets (12)
    launch.motion_search = MotionSearch::Full;
    launch.cuts.enabled = false;
    launch.temporal = false;
    pipeline->setParams(launch);
    ui::LiveController controller(*pipeline, options);
    ui::UiActions choose;
    choose.choose_style = 1;
    controller.apply(choose);
    const TemporalParams params = pipeline->params();
    EXPECT_EQ(params.analogy.kappa, 5);
    EXPECT_EQ(params.analogy.pca_dims, 12);
    EXPECT_EQ(params.analogy.ann_eps, 0.5f);
    EXPECT_EQ(params.motion_search, MotionSearch::Full);
    EXPECT_FALSE(params.cuts.enabled);
    EXPECT_FALSE(params.temporal);
    EXPECT_EQ(params.coherence.eps2, TemporalParams().coherence.eps2) << "a look the style leaves out is the default";
}

TEST_F(Controller, Eps2StepsReachThePipelineAndKeepEps1BelowThem) {
    ui::LiveController controller(*pipeline, options);
    TemporalParams low = controller.state().params;
    low.coherence.eps1 = low.coherence.eps2 = 0.5f;
    controller.state().params = low;
    ui::UiActions down;
    down.copy_threshold_steps = -2;
    controller.apply(down);
    EXPECT_NEAR(pipeline->params().coherence.eps2, 0.4, 1e-6);
    EXPECT_NEAR(pipeline->params().coherence.eps1, 0.4, 1e-6) << "eps1 <= eps2 kept";
    ui::UiActions up;
    up.copy_threshold_steps = 100;
    controller.apply(up);
    EXPECT_NEAR(pipeline->params().coherence.eps2, setting("eps2").max, 1e-6) << "held at the range's end";
}

TEST_F(Controller, APaintingDroppedBecomesAStyleOffTheCallersThreadAndIsChosen) {
    ui::LiveController controller(*pipeline, options);
    const std::string painting = path("my painting.png");
    writeImage(painting, readImage(kStyles + "/watercolour/Ap.png"));
    controller.drop({painting});
    EXPECT_NE(controller.state().message.find("making a style from"), std::string::npos) << controller.state().message;
    EXPECT_EQ(controller.state().styles.size(), 2u) << "drop() returned before the style was made";
    ASSERT_TRUE(syncUntil(controller, [&] { return controller.state().styles.size() == 3; }));
    const ui::StyleCard& made = controller.state().styles[2];
    EXPECT_EQ(made.folder.name, "my painting");
    EXPECT_TRUE(isStyleFolder(path("made/my painting")));
    EXPECT_EQ(controller.state().style_index, 2);
    EXPECT_FALSE(made.thumbnail.empty());
    const std::string ini = readText(path("made/my painting/style.ini"));
    EXPECT_NE(ini.find("structure = on"), std::string::npos) << ini;
    EXPECT_NE(ini.find("finest_candidate = coarser"), std::string::npos) << "as the bundled styles\n" << ini;
}

TEST_F(Controller, TwoFilesDroppedAreAPairAndThreeAreRefused) {
    ui::LiveController controller(*pipeline, options);
    ui::UiActions choose;
    choose.choose_style = 0;
    controller.apply(choose);
    const long serial = pipeline->settingsSerial();
    controller.drop({kStyles + "/watercolour/A.png", kStyles + "/watercolour/Ap.png"});
    EXPECT_EQ(controller.state().style_index, -1);
    EXPECT_GT(pipeline->settingsSerial(), serial) << "the pair was sent";
    controller.drop({"a.png", "b.png", "c.png"});
    EXPECT_EQ(controller.state().message, "3 files dropped: drop one painting, or A and A' together");
    controller.drop({kStyles + "/oil/A.png", path("missing.png")});
    EXPECT_NE(controller.state().message.find("missing.png"), std::string::npos) << controller.state().message;
}

TEST_F(Controller, AStyleNumberPastTheGalleryIsSaidAndNothingChanges) {
    ui::LiveController controller(*pipeline, options);
    const long serial = pipeline->settingsSerial();
    ui::UiActions choose;
    choose.choose_style = 8;
    controller.apply(choose);
    EXPECT_EQ(controller.state().message, "no style 9: the gallery has 2");
    EXPECT_EQ(pipeline->settingsSerial(), serial);
}

TEST_F(Controller, RecordingStartsAndStopsAndHoldsTheFramesBetween) {
    ui::LiveController controller(*pipeline, options);
    controller.state().record_path = path("live.mkv");
    pipeline->start();
    ui::UiActions record;
    record.toggle_record = true;
    controller.apply(record);
    EXPECT_TRUE(pipeline->stats().recording);
    ASSERT_TRUE(syncUntil(controller, [&] { return controller.takeFrame() && controller.shown().index >= 4; }));
    controller.apply(record);
    EXPECT_FALSE(pipeline->stats().recording);
    EXPECT_EQ(controller.state().message, "recording closed: " + path("live.mkv"));
    pipeline->stop();
    EXPECT_GE(test::countFrames(path("live.mkv")), 1);
    EXPECT_GE(controller.framesShown(), 1);
}

TEST_F(Controller, ARecordingNeverReplacesTheClipItReadsNorTheStylesFiles) {
    const std::string clip = path("clip.mp4");
    fs::copy_file(std::string(ANALOGIES_SOURCE_DIR) + "/recordings/demo.mp4", clip);
    const auto clip_size = fs::file_size(clip);
    SourceSpec source;
    source.file = clip;
    source.paced = false;
    const test::StyleImages style = test::bundledStyle();
    LivePipeline reading(source, style.a, style.a_prime, TemporalParams{}, PipelineOptions{{64, 48}, true});
    options.source_path = clip;
    ui::LiveController controller(reading, options);
    reading.start();
    ui::UiActions record;
    record.toggle_record = true;
    controller.state().record_path = clip;
    controller.apply(record);
    EXPECT_EQ(controller.state().message,
              "recording " + clip + " is the same file as input " + clip + ": an output must not overwrite an input");
    EXPECT_FALSE(reading.stats().recording);
    const std::string a = path("A.png");  // the pair's A: refused (a still is no recording either)
    fs::copy_file(kStyles + "/oil/A.png", a);
    controller.state().a_path = a;
    controller.state().record_path = a;
    controller.apply(record);
    EXPECT_FALSE(reading.stats().recording) << controller.state().message;
    EXPECT_EQ(readText(a), readText(kStyles + "/oil/A.png"));
    reading.stop();
    EXPECT_EQ(fs::file_size(clip), clip_size);
    EXPECT_EQ(test::countFrames(clip), test::countFrames(std::string(ANALOGIES_SOURCE_DIR) + "/recordings/demo.mp4"));
}

// The keyframes are the window's files too: a recording as a sequence named as they are (NNNNN.png) would
// replace them once it closed.
TEST_F(Controller, ARecordingNeverReplacesAKeyframesFilesAndANamelessOneIsSaid) {
    ui::LiveController controller(*pipeline, options);
    pipeline->start();
    ASSERT_TRUE(syncUntil(controller, [&] { return controller.takeFrame(); }));
    ui::UiActions keyframe;
    keyframe.add_keyframe = true;
    controller.apply(keyframe);
    ASSERT_TRUE(syncUntil(controller, [&] { return controller.state().keyframes.size() == 1; }));
    const std::string frame = path("keyframes/00001.png"), painting = path("keyframes/00001-paint.png");
    ASSERT_TRUE(fs::exists(frame) && fs::exists(painting));
    ui::UiActions record;
    record.toggle_record = true;
    for (const std::string& sequence : {path("keyframes/%05d.png"), path("keyframes/%05d-paint.png")}) {
        controller.state().record_path = sequence;
        controller.apply(record);
        EXPECT_FALSE(pipeline->stats().recording) << sequence;
        EXPECT_NE(controller.state().message.find("recording " + sequence + " is the same file as keyframe "),
                  std::string::npos)
            << controller.state().message;
    }
    controller.state().record_path = "";
    controller.apply(record);
    EXPECT_FALSE(pipeline->stats().recording);
    EXPECT_EQ(controller.state().message.rfind("recording: no file name", 0), 0u) << controller.state().message;
    pipeline->stop();
}

TEST_F(Controller, AKeyframeIsTheShownFrameWrittenToPaint) {
    ui::LiveController controller(*pipeline, options);
    ui::UiActions keyframe;
    keyframe.add_keyframe = true;
    controller.apply(keyframe);
    EXPECT_EQ(controller.state().message, "no input frame yet to keep as a keyframe");
    pipeline->start();
    ASSERT_TRUE(syncUntil(controller, [&] { return controller.takeFrame(); }));
    controller.apply(keyframe);
    ASSERT_TRUE(syncUntil(controller, [&] { return controller.state().keyframes.size() == 1; }));
    const ui::KeyframeCard& card = controller.state().keyframes[0];
    EXPECT_FALSE(card.painted);
    EXPECT_EQ(card.thumbnail.size(), cv::Size(64, 48)) << "the frame, while it waits for its painting";
    EXPECT_EQ(card.texture, 0u);
    pipeline->stop();
}

}  // namespace
}  // namespace analogies
