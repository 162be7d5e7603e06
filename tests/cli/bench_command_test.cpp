// `analogies bench video`'s ratios (against --independent and a saved baseline) and `bench
// compare`, on a tiny clip: what they print, not how fast this machine is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "support/cli_runner.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

const std::string kBench = "bench video -i " + test::demoClip() + " --size 64x48 --frames 5";

class BenchCommand : public test::TempFolderTest {};

TEST_F(BenchCommand, VideoGivesItsRatioAgainstIndependentAndAgainstASavedBaseline) {
    const test::Outcome saved = test::runCli(kBench + " --independent-frames 4 --save-baseline " + path("base.txt"));
    ASSERT_EQ(saved.exit_code, 0) << saved.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(saved.output, m,
                                  std::regex("against --independent \\(the same frames, this process, 1 "
                                             "steady\\): ([0-9.]+) ms vs ([0-9.]+) ms median: ([0-9.]+)x")))
        << saved.output;
    // The medians are printed to 0.1 ms: the ratio of the printed figures is within their rounding.
    const double temporal = std::stod(m[1]), alone = std::stod(m[2]);
    EXPECT_NEAR(std::stod(m[3]), temporal / alone, 0.05 / alone + 0.05 * temporal / (alone * alone) + 0.001);
    std::ifstream file(path("base.txt"));
    std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(std::regex_search(text, std::regex("median_ms=[0-9.]+\n"))) << text;
    EXPECT_TRUE(std::regex_search(text, std::regex("independent_median_ms=[0-9.]+\n"))) << text;

    const test::Outcome again = test::runCli("bench video -i " + test::demoClip() +
                                             " --size 80x60 --frames 5 --independent-frames 0 "
                                             "--baseline " +
                                             path("base.txt"));
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(again.output.find("against " + path("base.txt") + " (saved "), std::string::npos) << again.output;
    EXPECT_NE(again.output.find("note: the baseline's size was 64x48, this run's is 80x60"), std::string::npos)
        << again.output;
    EXPECT_EQ(again.output.find("against --independent"), std::string::npos);

    std::ofstream(path("bad.txt")) << "median_ms=12\nthis is not a figure\n";
    const test::Outcome bad = test::runCli(kBench + " --baseline " + path("bad.txt"));
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.output.find(path("bad.txt") + ":2: not a key=value line"), std::string::npos) << bad.output;
}

// Without -i it times the clip the product ships, found from its own place as the styles are.
TEST_F(BenchCommand, VideoTimesTheBundledDemoClipByDefault) {
    const test::Outcome r = test::runCli("bench video --size 64x48 --frames 4 --independent-frames 0 --first-frames 0");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(
        r.output.find("bench video: " + std::filesystem::canonical(test::demoClip()).string() + " at 64x48, 4 frames"),
        std::string::npos)
        << r.output;
}

// bench quality reads the checkout's fetched test data by default: an executable in a checkout
// that lacks it names the first file it lacks there, and --data.
TEST_F(BenchCommand, QualityNamesTheFetchedFileItLacks) {
    std::filesystem::create_directories(path("checkout/build"));
    std::filesystem::copy_file(ANALOGIES_EXE, path("checkout/build/analogies"));
    std::filesystem::copy_file(std::filesystem::path(ANALOGIES_EXE).parent_path() / "analogies-full",
                               path("checkout/build/analogies-full"));
    const test::Outcome r = test::runShell(path("checkout/build/analogies") + " bench quality");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.output, "analogies bench: error: " + std::filesystem::canonical(path("checkout")).string() +
                            "/tests/data/debian/stills/baboon.jpg: missing (scripts/setup.sh in the checkout fetches "
                            "it); give --data DIR\n");
}

TEST_F(BenchCommand, CompareRunsBothBuildsInTurnAndGivesTheRatio) {
    const test::Outcome r =
        test::runCli("bench compare --old " + std::string(ANALOGIES_EXE) + " --new " + std::string(ANALOGIES_EXE) +
                     " --rounds 2 --bench \"-i " + test::demoClip() + " --size 64x48 --frames 4\"");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("bench compare: 2 rounds each, in turn"), std::string::npos) << r.output;
    // One build against itself: the figure is noise (a loaded machine slows one round, not the
    // other), so what is checked is that the ratio is the two medians' and lies in its rounds'.
    std::smatch m;
    const std::string number = "([0-9.]+)";
    double median_ms[2];
    for (int b = 0; b < 2; ++b) {
        const std::string build = (b == 0 ? "old " : "new ") + std::string(ANALOGIES_EXE);
        ASSERT_TRUE(std::regex_search(r.output, m, std::regex("\n" + build + " +" + number + " "))) << r.output;
        median_ms[b] = std::stod(m[1]);
        EXPECT_GT(median_ms[b], 0.0) << r.output;
    }
    ASSERT_TRUE(std::regex_search(r.output, m,
                                  std::regex("new / old: " + number + "x the time \\(per round: median " + number +
                                             ", min " + number + ", max " + number + "\\)")))
        << r.output;
    const double ratio = std::stod(m[1]), round_min = std::stod(m[3]), round_max = std::stod(m[4]);
    // The medians are printed to 0.05 ms, the ratio to 0.0005.
    EXPECT_NEAR(ratio, median_ms[1] / median_ms[0], ratio * (0.05 / median_ms[0] + 0.05 / median_ms[1]) + 0.0005)
        << r.output;
    EXPECT_LE(round_min, std::stod(m[2])) << r.output;
    EXPECT_LE(std::stod(m[2]), round_max) << r.output;
    const test::Outcome missing =
        test::runCli("bench compare --old /nonexistent/analogies --new " + std::string(ANALOGIES_EXE));
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.output.find("/nonexistent/analogies: not an executable"), std::string::npos) << missing.output;
}

TEST_F(BenchCommand, CompareSplitsBenchAsAShellDoesAndItsOptionsOverrideItsOwn) {
    std::filesystem::create_directory(path("a b"));
    std::filesystem::copy_file(test::demoClip(), path("a b/clip.mp4"));
    const std::string compare = "bench compare --old " + std::string(ANALOGIES_EXE) + " --new " +
                                std::string(ANALOGIES_EXE) + " --rounds 1 --bench ";
    // A quoted path with a space; --independent-frames, which compare gives too, once.
    const test::Outcome r =
        test::runCli(compare + "\"-i '" + path("a b/clip.mp4") + "' --size 64x48 --frames=4 --independent-frames 4\"");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("new / old: "), std::string::npos) << r.output;
    const test::Outcome bad =
        test::runCli(compare + "\"-i " + test::demoClip() + " --size 64x48 --frames 4 --kappa 'not a number'\"");
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.output.find("\nanalogies bench: error: " + std::string(ANALOGIES_EXE) +
                              ": bench video failed (exit 2): "
                              "analogies bench: --kappa must be a number in [0, 100], got 'not a number'\n"),
              std::string::npos)
        << bad.output;
    const test::Outcome open_quote = test::runCli(compare + "\"--frames '4\"");
    EXPECT_EQ(open_quote.exit_code, 2);
    EXPECT_NE(open_quote.output.find("--bench: a ' without its closing ' in '--frames '4'"), std::string::npos)
        << open_quote.output;
}

}  // namespace
}  // namespace analogies
