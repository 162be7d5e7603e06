// Outputs never destroy inputs, runs never corrupt each other's output, and an interrupted or
// killed run leaves nothing broken under the name asked for (the reliability issue's data classes).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <string>

#include "io/video_io.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

using test::Outcome;
using test::runCli;

const std::string kSource = ANALOGIES_SOURCE_DIR;

std::string contents(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

class OutputSafety : public test::TempFolderTest {
protected:
    void SetUp() override {
        TempFolderTest::SetUp();
        fs::copy_file(kSource + "/recordings/demo.png", path("b.png"));
        fs::copy_file(kSource + "/tests/data/labels_vtest.mkv", path("clip.mkv"));
        fs::create_symlink(path("b.png"), path("link.png"));
        fs::create_hard_link(path("clip.mkv"), path("hard.mkv"));
        fs::create_directory(path("seq"));
        for (int i = 1; i <= 3; ++i) fs::copy_file(path("b.png"), path("seq/000" + std::to_string(i) + ".png"));
    }
};

// Each command line names one file twice; it is refused before any work (exit 2, one line naming
// both), and every file is as it was.
TEST_F(OutputSafety, AnOutputIsNeverAnInputNorAnotherOutput) {
    const std::string b = path("b.png"), clip = path("clip.mkv");
    struct Case {
        std::string args, message;
    };
    const Case cases[] = {
        {"image --b " + b + " -o " + b, "-o " + b + " is the same file as --b " + b},
        {"image --b " + b + " -o " + path("link.png"), "is the same file as --b"},
        {"image --b " + b + " -o " + path("x.png") + " --save-source-map " + path("./x.png"), "give each output its own name"},
        {"image --a " + b + " --ap " + path("seq/0001.png") + " --b " + path("seq/0002.png") + " -o " + path("seq/0001.png"),
         "is the same file as --ap"},
        {"video -i " + clip + " -o " + clip, "is the same file as -i"},
        {"video -i " + clip + " -o " + path("hard.mkv"), "is the same file as -i"},
        {"video -i " + clip + " -o " + path("o.mkv") + " --stats " + clip, "--stats " + clip + " is the same file as -i"},
        {"video -i " + clip + " -o " + path("o.mkv") + " --save-modes " + path("o.mkv"), "give each output its own name"},
        {"video -i " + path("seq/%04d.png") + " -o " + path("o.mkv") + " --contact-sheet " + path("seq/0002.png"),
         "is the same file as -i"},
        {"image --style " + path("style") + " --b " + b + " -o " + path("style/Ap.png"), "is the same file as --style"},
        {"video --style " + path("style") + " -i " + clip + " -o " + path("o.mkv") + " --stats " + path("style/style.ini"),
         "--stats " + path("style/style.ini") + " is the same file as --style"},
        {"video -i " + clip + " -o ''", "-o needs a OUTPUT, got an empty one"},
        {"live --headless -i " + clip + " --record " + clip, "--record " + clip + " is the same file as -i"},
        // A stream that is a file redirected: the output would replace it, or grow it while it is read.
        {"video -i - -o " + clip + " < " + clip, "-o " + clip + " is the same file as -i - (stdin)"},
        {"live --headless -i - --record " + clip + " < " + clip, "--record " + clip + " is the same file as -i - (stdin)"},
        {"labels -i " + clip + " -o " + path("hard.mkv"), "is the same file as -i"},
        // The style cache is a folder the run may create: never where an output goes, nor an input.
        {"image --b " + b + " -o " + path("new.png") + " --style-cache " + path("new.png"), "give each output its own name"},
        {"video -i " + clip + " -o " + path("new.mkv") + " --style-cache " + path("new.mkv"), "give each output its own name"},
        {"video -i " + clip + " -o " + path("o.mkv") + " --style-cache " + clip, "--style-cache " + clip + " is the same file as -i"},
        {"styles --sheet " + b + " -i " + b, "is the same file as -i"},
        {"style make --painting " + path("seq/0003.png") + " -o " + path("seq") + " --force", "is the same file as --painting"},
    };
    fs::rename(path("seq/0003.png"), path("seq/Ap.png"));
    ASSERT_EQ(runCli("style make --painting " + b + " -o " + path("style")).exit_code, 0);
    const std::string before_b = contents(b), before_clip = contents(clip), before_ap = contents(path("seq/Ap.png"));
    for (Case c : cases) {
        c.args = std::regex_replace(c.args, std::regex("seq/0003.png"), "seq/Ap.png");
        const Outcome r = runCli(c.args);
        EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    }
    // Frames on a stdout that appends to the clip read: the run would read its own frames back.
    const Outcome appended =
        test::runShell("{ " + std::string(ANALOGIES_EXE) + " video -i " + clip + " -o - >> " + clip + "; }");
    EXPECT_EQ(appended.exit_code, 2) << appended.output.substr(0, 200);
    EXPECT_NE(appended.output.find("-o - (stdout) is the same file as -i " + clip), std::string::npos)
        << appended.output.substr(0, 200);
    // A style sheet onto one of the styles it reads.
    const Outcome sheet = runCli("styles --sheet " + path("style/A.png") + " -i " + clip + " --frames 1",
                                 "ANALOGIES_STYLES=" + dir_.string());
    EXPECT_EQ(sheet.exit_code, 2) << sheet.output;
    EXPECT_NE(sheet.output.find("--sheet " + path("style/A.png") + " is the same file as --style"), std::string::npos)
        << sheet.output;
    EXPECT_EQ(contents(b), before_b);
    EXPECT_EQ(contents(clip), before_clip);
    EXPECT_EQ(contents(path("seq/Ap.png")), before_ap);
    EXPECT_FALSE(fs::exists(path("o.mkv")));
    EXPECT_FALSE(fs::exists(path("x.png")));
    EXPECT_FALSE(fs::exists(path("new.png")));
    EXPECT_FALSE(fs::exists(path("new.mkv")));
    EXPECT_TRUE(partialFiles().empty());
}

// Two runs at once onto one output: each writes its own partial file, and the name ends up with
// one whole, playable file.
TEST_F(OutputSafety, TwoRunsOntoOneOutputLeaveOneWholeFile) {
    const std::string run = std::string(ANALOGIES_EXE) + " video -i " + path("clip.mkv") + " --size 160x120 -o " +
                            path("same.mkv");
    const Outcome r = test::runShell("(" + run + " > " + path("one.log") + " 2>&1 & " + run + " > " + path("two.log") +
                                     " 2>&1; wait)");
    EXPECT_NE(contents(path("one.log")).find("30 frames 160x120"), std::string::npos) << contents(path("one.log"));
    EXPECT_NE(contents(path("two.log")).find("30 frames 160x120"), std::string::npos) << contents(path("two.log"));
    EXPECT_EQ(test::countFrames(path("same.mkv")), 30);
    EXPECT_TRUE(partialFiles().empty()) << r.output;
}

TEST_F(OutputSafety, SighupKeepsEveryFinishedFrameAsSigtermDoes) {
    // vtest.avi: far more frames than 4 s make at 320x240 (at 160x120 they take under 4 s now)
    const Outcome r = runCli("video -i " + test::dataPath("video/vtest.avi") + " --size 320x240 -o " + path("cut.mkv"),
                             "timeout --preserve-status -s HUP 4");
    EXPECT_EQ(r.exit_code, 130) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("(\\d+) frames 320x240 \\(interrupted"))) << r.output;
    EXPECT_GT(std::stoi(m[1]), 0);
    EXPECT_EQ(test::countFrames(path("cut.mkv")), std::stoi(m[1]));
    EXPECT_TRUE(partialFiles().empty());
}

// SIGKILL leaves the partial file (nothing can clean up after it); the next run names it, and
// still writes its own output whole.
TEST_F(OutputSafety, APartialLeftBySigkillIsNamedByTheNextRun) {
    const std::string args = "video -i " + test::dataPath("video/vtest.avi") + " --size 160x120 -o " + path("cut.mkv");
    runCli(args, "timeout -s KILL 3");
    ASSERT_EQ(partialFiles().size(), 1u) << "a killed run keeps its partial file";
    EXPECT_FALSE(fs::exists(path("cut.mkv")));
    const Outcome next = runCli(args + " --frames 3");
    EXPECT_EQ(next.exit_code, 0) << next.output;
    EXPECT_NE(next.output.find("/" + partialFiles().front() + " was left by a run that was killed"), std::string::npos)
        << next.output;
    EXPECT_EQ(test::countFrames(path("cut.mkv")), 3);
}

// A side output that cannot be written at the end (its folder removed mid-run) fails the run,
// and nothing is left under -o's name.
TEST_F(OutputSafety, AFailedSideOutputLeavesNothingUnderTheOutputsName) {
    fs::create_directory(path("side"));
    // The folder goes once the run has made its partial file, long before its 60 frames are done.
    const Outcome r = test::runShell("(" + std::string(ANALOGIES_EXE) + " video -i " + test::dataPath("video/vtest.avi") +
                                     " --size 160x120 --frames 60 -o " + path("out.mkv") + " --stats " +
                                     path("side/stats.csv") + " & while ! ls " + dir_.string() +
                                     "/.out.partial-* >/dev/null 2>&1; do sleep 0.02; done; rm -r " + path("side") +
                                     "; wait $!)");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(path("side/stats.csv") + ": could not be created"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.mkv")));
    EXPECT_TRUE(partialFiles().empty());
}

TEST_F(OutputSafety, NamesTooLongForTheirPartialFileAndFoldersAreRefusedBeforeWork) {
    const std::string too_long = path(std::string(240, 'n') + ".png");
    const Outcome r = runCli("image --b " + path("b.png") + " -o " + too_long);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("the file name is too long: its partial file would need"), std::string::npos) << r.output;
    const std::string fits = path(std::string(200, 'n') + ".png");
    EXPECT_EQ(runCli("image --b " + path("b.png") + " -o " + fits).exit_code, 0);
    EXPECT_TRUE(fs::exists(fits));
    const Outcome folder = runCli("video -i " + path("clip.mkv") + " -o " + path("seq"));
    EXPECT_NE(folder.exit_code, 0);
    EXPECT_NE(folder.output.find(path("seq") + ": "), std::string::npos) << folder.output;
    EXPECT_TRUE(partialFiles().empty());
}

// Raw YUYV frames have no header: --virtual-camera replaces a file that holds something only
// where its name says it is raw video; a user's video is refused before any work, as it was.
TEST_F(OutputSafety, TheVirtualCameraNeverTruncatesAFileThatIsNotRawVideo) {
    fs::copy_file(path("clip.mkv"), path("mine.mp4"));
    const std::string before = contents(path("mine.mp4"));
    const std::string live = "live --headless --lock-step --frames 2 --size 64x48 -i " + path("clip.mkv") + " --virtual-camera ";
    const Outcome refused = runCli(live + path("mine.mp4"));
    EXPECT_EQ(refused.exit_code, 2) << refused.output;
    EXPECT_NE(refused.output.find(path("mine.mp4") + ": is a file that holds something"), std::string::npos) << refused.output;
    EXPECT_EQ(contents(path("mine.mp4")), before);
    std::ofstream(path("earlier.yuyv")) << std::string(64 * 48 * 2, 'x');
    const Outcome raw = runCli(live + path("earlier.yuyv"));
    EXPECT_EQ(raw.exit_code, 0) << raw.output;
    EXPECT_EQ(fs::file_size(path("earlier.yuyv")), 2u * 64 * 48 * 2);
    // A raw name that is a link to a user's file, or another name of it, is that file.
    fs::create_symlink(path("mine.mp4"), path("link.yuv"));
    fs::create_hard_link(path("mine.mp4"), path("hard.yuv"));
    for (const std::string name : {"link.yuv", "hard.yuv"}) {
        const Outcome linked = runCli(live + path(name));
        EXPECT_EQ(linked.exit_code, 2) << linked.output;
        EXPECT_NE(linked.output.find(path(name) + ": is a file that holds something"), std::string::npos) << linked.output;
        EXPECT_EQ(contents(path("mine.mp4")), before);
    }
}

// --force replaces a style folder's own files, never those of a folder that is not a style.
TEST_F(OutputSafety, StyleMakeForceNeverReplacesTheFilesOfAFolderThatIsNoStyle) {
    fs::create_directory(path("photos"));
    fs::copy_file(path("b.png"), path("photos/A.png"));
    fs::copy_file(path("b.png"), path("photos/thumb.png"));
    const std::string before = contents(path("photos/A.png"));
    const Outcome r = runCli("style make --painting " + path("b.png") + " --force -o " + path("photos"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(path("photos") + ": not a style folder (it has no A.png and Ap.png); --force would replace "
                                             "its A.png, thumb.png"), std::string::npos) << r.output;
    EXPECT_EQ(contents(path("photos/A.png")), before);
    EXPECT_EQ(contents(path("photos/thumb.png")), before);
    EXPECT_FALSE(fs::exists(path("photos/style.ini")));
    fs::create_directory(path("empty"));
    EXPECT_EQ(runCli("style make --painting " + path("b.png") + " --force -o " + path("empty")).exit_code, 0);
    EXPECT_EQ(runCli("style make --painting " + path("b.png") + " --radius 6 --force -o " + path("empty")).exit_code, 0);
}

// A source map holds A' coordinates (beyond 255 in the default style) and a mode map exact
// colours: a format that cannot hold them is refused before any work.
TEST_F(OutputSafety, MapsAreRefusedInFormatsThatCannotHoldThem) {
    const std::string image = "image --b " + path("b.png") + " -o " + path("o.png") + " --save-source-map ";
    const std::string video = "video -i " + path("clip.mkv") + " --size 64x48 -o " + path("o.mkv") + " --save-modes ";
    struct Case {
        std::string args, message;
    };
    const Case cases[] = {
        {image + path("map.jpg"), "--save-source-map " + path("map.jpg") + ": a lossy format"},
        {image + path("map.bmp"), "--save-source-map " + path("map.bmp") + ": at most 8 bits a channel, and the values reach "},
        {video + path("modes.mp4"), "--save-modes " + path("modes.mp4") + ": a lossy format"},
        {video + path("modes.y4m"), "--save-modes " + path("modes.y4m") + ": a lossy format"},
        {video + path("m%03d.jpg"), "--save-modes " + path("m%03d.jpg") + ": a lossy format"},
    };
    for (const Case& c : cases) {
        const Outcome r = runCli(c.args);
        EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    }
    EXPECT_FALSE(fs::exists(path("o.png")));
    EXPECT_FALSE(fs::exists(path("o.mkv")));
    EXPECT_EQ(runCli("image --a " + path("seq/0001.png") + " --ap " + path("seq/0002.png") + " --b " + path("b.png") +
                     " -o " + path("o.png") + " --save-source-map " + path("map.tif")).exit_code, 0);
}

}  // namespace
}  // namespace analogies
