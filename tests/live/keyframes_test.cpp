// The live window's keyframes without a window: the folder a keyframe is written to, the paint
// file watched, and the worker that builds a painted keyframe's style.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "io/image_io.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"
#include "ui/live_keyframes.hpp"

namespace analogies {
namespace {

namespace fs = std::filesystem;
using ui::KeyframeList;
using ui::KeyframeWorker;

const cv::Size kFrameSize(64, 48);

class Keyframes : public test::TempFolderTest {
protected:
    void SetUp() override {
        TempFolderTest::SetUp();
        cv::cvtColor(test::randomTexture(kFrameSize, 7), frame_, cv::COLOR_GRAY2BGR);
        painting_ = cv::Scalar::all(255) - frame_;
    }
    cv::Mat frame_, painting_;
};

TEST_F(Keyframes, AKeyframeIsTheFrameAndACopyToPaintNumberedAfterTheFolders) {
    fs::create_directories(dir_ / "kf");
    std::ofstream(dir_ / "kf/00004-paint.png") << "an earlier run's";
    KeyframeList list(path("kf"));
    EXPECT_EQ(list.add(frame_), 0);
    EXPECT_EQ(list.add(frame_), 1);
    ASSERT_EQ(list.keyframes().size(), 2u);
    EXPECT_EQ(list.keyframes()[0].frame_path, path("kf/00005.png"));
    EXPECT_EQ(list.keyframes()[1].paint_path, path("kf/00006-paint.png"));
    EXPECT_EQ(cv::norm(readImage(path("kf/00005.png")), frame_, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(readImage(path("kf/00005-paint.png")), frame_, cv::NORM_INF), 0.0);
    std::vector<std::string> notes;
    EXPECT_TRUE(list.poll(notes).empty());  // the copy as written is no painting
    EXPECT_TRUE(notes.empty());
}

// Another window or `analogies keyframes` writing into the folder between the look at its
// numbers and the write: the copy to paint is written only where no file has that name yet.
TEST_F(Keyframes, ACopyToPaintNeverReplacesAFileOfItsName) {
    writeImage(path("paint.png"), painting_);
    try {
        writeImage(path("paint.png"), frame_, Existing::Keep);
        ADD_FAILURE() << "written over";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), path("paint.png") + ": is there already: it is kept");
    }
    EXPECT_EQ(cv::norm(readImage(path("paint.png")), painting_, cv::NORM_INF), 0.0);
    writeImage(path("new.png"), frame_, Existing::Keep);
    EXPECT_EQ(cv::norm(readImage(path("new.png")), frame_, cv::NORM_INF), 0.0);
    EXPECT_TRUE(partialFiles().empty());
}

TEST_F(Keyframes, APaintingIsTakenOnlyOnceWholeAndOfTheFramesSize) {
    KeyframeList list(path("kf"));
    list.add(frame_);
    const std::string paint = list.keyframes()[0].paint_path;
    std::vector<std::string> notes;

    // Half a PNG, then more of it: said once, taken neither time.
    test::writePngInPlace(paint, painting_, 0.5);
    EXPECT_TRUE(list.poll(notes).empty());
    EXPECT_TRUE(list.poll(notes).empty());
    test::writePngInPlace(paint, painting_, 0.99);
    EXPECT_TRUE(list.poll(notes).empty());
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_EQ(notes[0].rfind(paint + ": ", 0), 0u) << notes[0];
    EXPECT_NE(notes[0].find("not taken until it reads whole"), std::string::npos) << notes[0];

    test::writePngInPlace(paint, painting_);
    EXPECT_EQ(list.poll(notes), std::vector<int>{0});
    EXPECT_EQ(cv::norm(list.keyframes()[0].painting, painting_, cv::NORM_INF), 0.0);
    EXPECT_EQ(list.keyframes()[0].painting_version, 1);
    EXPECT_EQ(notes.size(), 1u);

    // Another size: refused in one line, the painting kept.
    cv::Mat larger;
    cv::resize(frame_, larger, kFrameSize * 2);
    writeImage(paint, larger);
    EXPECT_TRUE(list.poll(notes).empty());
    ASSERT_EQ(notes.size(), 2u);
    EXPECT_EQ(notes[1], paint + ": the painting is 128x96 but its frame is 64x48: paint over the copy at its own size");
    EXPECT_EQ(cv::norm(list.keyframes()[0].painting, painting_, cv::NORM_INF), 0.0);
}

// The next keyframe style the worker has ready (a minute at most).
std::optional<ui::PreparedKeyframe> waitForPrepared(KeyframeWorker& worker) {
    std::optional<ui::PreparedKeyframe> prepared;
    for (int i = 0; i < 6000 && !prepared; ++i) {
        prepared = worker.takePrepared();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return prepared;
}

TEST_F(Keyframes, TheWorkerBuildsAPaintedKeyframesStyleOffTheCallersThread) {
    KeyframeWorker worker(path("kf"), TemporalParams());
    worker.add(frame_);
    std::vector<std::string> notes;
    for (int i = 0; i < 1000 && notes.empty(); ++i) {
        notes = worker.takeNotes();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_EQ(notes[0], "keyframe 1: wrote " + path("kf/00001.png") + " and " + path("kf/00001-paint.png") +
                            ": paint over the copy and save it");
    writeImage(path("kf/00001-paint.png"), painting_);
    const std::optional<ui::PreparedKeyframe> prepared = waitForPrepared(worker);
    ASSERT_TRUE(prepared);
    EXPECT_EQ(prepared->index, 0);
    ASSERT_EQ(worker.rows().size(), 1u);
    EXPECT_TRUE(worker.rows()[0].painted);
    // Built and run once on its own frame: the next frame goes on from it, as no first frame.
    const FrameResult next = prepared->synthesizer->process(frame_);
    EXPECT_FALSE(next.stats.first);
    EXPECT_LT(cv::norm(next.output, painting_, cv::NORM_L1) / painting_.total() / 3, 10.0);
}

TEST_F(Keyframes, TheLastPaintedIsUsedAndAnotherPaintedOneCanBeChosen) {
    KeyframeWorker worker(path("kf"), TemporalParams());
    worker.add(frame_);
    worker.add(painting_);
    for (int i = 0; i < 1000 && worker.rows().size() < 2; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_EQ(worker.rows().size(), 2u);
    writeImage(path("kf/00002-paint.png"), frame_);
    std::optional<ui::PreparedKeyframe> prepared = waitForPrepared(worker);
    ASSERT_TRUE(prepared);
    EXPECT_EQ(prepared->index, 1);
    writeImage(path("kf/00001-paint.png"), painting_);
    prepared = waitForPrepared(worker);
    ASSERT_TRUE(prepared);
    EXPECT_EQ(prepared->index, 0);
    worker.use(1);
    prepared = waitForPrepared(worker);
    ASSERT_TRUE(prepared);
    EXPECT_EQ(prepared->index, 1);
    const std::vector<ui::KeyframeRow> rows = worker.rows();
    EXPECT_TRUE(rows[0].painted && rows[1].painted);
    EXPECT_EQ(rows[1].number, 2);
}

}  // namespace
}  // namespace analogies
