#include <gtest/gtest.h>

#include <cstring>
#include <new>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/style_model.hpp"
#include "engine/style_model_store.hpp"
#include "eval/known_filters.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

cv::Mat colourTexture(cv::Size size, int seed) {
    cv::Mat bgr;
    cv::cvtColor(test::randomTexture(size, seed), bgr, cv::COLOR_GRAY2BGR);
    return bgr;
}

bool indexed(const SourceLevel& level) { return level.index && level.index->size() == level.width() * level.height(); }

// Bytes in memory, for the round trip.
class MemorySink : public ModelSink {
public:
    void write(const void* data, size_t bytes) override {
        const auto* p = static_cast<const uint8_t*>(data);
        bytes_.insert(bytes_.end(), p, p + bytes);
    }
    std::vector<uint8_t> bytes_;
};

class MemorySource : public ModelSource {
public:
    explicit MemorySource(const std::vector<uint8_t>& bytes) : bytes_(bytes) {}
    void read(void* data, size_t bytes) override {
        if (bytes > remaining()) throw ModelFormatError("truncated");
        std::memcpy(data, bytes_.data() + at_, bytes);
        at_ += bytes;
    }
    size_t remaining() const override { return bytes_.size() - at_; }

private:
    const std::vector<uint8_t>& bytes_;
    size_t at_ = 0;
};

TEST(StyleModel, LevelsAreIndexedOneByOneWhenAsked) {
    const cv::Mat a = colourTexture({320, 240}, 7);
    StyleModel model(a, gaussianBlur(a), a.size(), AnalogyParams{});
    ASSERT_EQ(model.levels(), 4);
    for (int i = 0; i < model.levels(); ++i) EXPECT_FALSE(indexed(model.level(i))) << "level " << i;
    model.indexLevel(1);
    EXPECT_TRUE(indexed(model.level(1)));
    EXPECT_FALSE(indexed(model.level(0)));
    EXPECT_FALSE(indexed(model.finest()));
    model.indexAllLevels();
    for (int i = 0; i < model.levels(); ++i) EXPECT_TRUE(indexed(model.level(i))) << "level " << i;
}

TEST(StyleModel, ExampleLumaIsTheExamplesOwn) {
    const cv::Mat a = colourTexture({160, 120}, 8);
    const StyleModel model(a, gaussianBlur(a), a.size(), AnalogyParams{});
    cv::Mat grey;
    cv::cvtColor(a, grey, cv::COLOR_BGR2GRAY);
    cv::Scalar mean, stddev;
    cv::meanStdDev(grey, mean, stddev);
    EXPECT_NEAR(model.exampleLuma().mean, mean[0], 1.0);
    EXPECT_NEAR(model.exampleLuma().stddev, stddev[0], 1.0);
}

TEST(StyleModel, StructureIsAnotherModelAndComesBackWithItsBytes) {
    const cv::Mat a = colourTexture({200, 150}, 9);
    AnalogyParams plain, carried;
    carried.structure = StructureMode::On;
    const cv::Size target(160, 120);
    EXPECT_NE(styleModelKey(1, a.size(), target, plain), styleModelKey(1, a.size(), target, carried));
    StyleModel model(a, gaussianBlur(a), target, carried);
    model.indexAllLevels();
    MemorySink sink;
    model.write(sink);
    MemorySource source(sink.bytes_);
    const StyleModel back = StyleModel::read(source);
    // One pixel's vector, gathered through each model's own layout: the weight came back.
    const SourceLevel &was = model.finest(), &is = back.finest();
    std::vector<float> written(was.layout.dims()), read(is.layout.dims());
    was.layout.gather(was.planes, 10, 10, written.data());
    is.layout.gather(is.planes, 10, 10, read.data());
    EXPECT_EQ(written, read);
    const StyleModel paper(a, gaussianBlur(a), target, plain);
    std::vector<float> paper_vector(paper.finest().layout.dims());
    paper.finest().layout.gather(paper.finest().planes, 10, 10, paper_vector.data());
    EXPECT_NE(written, paper_vector) << "structure weighs the unfiltered 5x5 more";
}

TEST(StyleModel, EveryStructureModeComesBackAndNoOtherIsRead) {
    const cv::Mat a = colourTexture({96, 72}, 11);
    for (StructureMode mode : {StructureMode::Off, StructureMode::On, StructureMode::Flat}) {
        AnalogyParams params;
        params.levels = 2;
        params.structure = mode;
        StyleModel model(a, gaussianBlur(a), a.size(), params);
        model.indexAllLevels();
        MemorySink sink, again;
        model.write(sink);
        MemorySource source(sink.bytes_);
        StyleModel::read(source).write(again);
        EXPECT_EQ(sink.bytes_[0], static_cast<uint8_t>(mode)) << "the mode is the stream's first field";
        EXPECT_EQ(sink.bytes_, again.bytes_) << "mode " << static_cast<int>(mode);
        std::vector<uint8_t> bytes = sink.bytes_;
        bytes[0] = 3;  // the structure mode, first in the stream: one past Flat
        MemorySource damaged(bytes);
        EXPECT_THROW(StyleModel::read(damaged), ModelFormatError);
    }
}

TEST(StyleModel, ReadBackIsTheSameModel) {
    const cv::Mat a = colourTexture({200, 150}, 9);
    StyleModel model(a, gaussianBlur(a), {160, 120}, AnalogyParams{});
    model.indexAllLevels();
    MemorySink sink;
    model.write(sink);
    MemorySource source(sink.bytes_);
    const StyleModel back = StyleModel::read(source);
    EXPECT_EQ(source.remaining(), 0u);
    ASSERT_EQ(back.levels(), model.levels());
    EXPECT_EQ(cv::norm(back.filteredColour(), model.filteredColour(), cv::NORM_INF), 0.0);
    EXPECT_EQ(back.exampleLuma().mean, model.exampleLuma().mean);
    for (int i = 0; i < model.levels(); ++i) {
        const SourceLevel &was = model.level(i), &is = back.level(i);
        EXPECT_EQ(cv::norm(was.planes.filtered, is.planes.filtered, cv::NORM_INF), 0.0);
        // Queries from another image find the same rows in both.
        std::vector<float> feature(was.layout.dims()), projected(was.pca.outputDims()), again(projected.size());
        int differences = 0;
        for (int y = 0; y < was.height(); y += 3)
            for (int x = 0; x < was.width(); x += 3) {
                LevelPlanes target{was.planes.unfiltered, was.planes.filtered, was.planes.coarse_unfiltered,
                                   was.planes.coarse_filtered};
                was.layout.gather(target, (x * 7) % was.width(), y, feature.data());
                was.pca.project(feature.data(), projected.data());
                is.pca.project(feature.data(), again.data());
                differences +=
                    projected != again || was.index->nearest(projected.data()) != is.index->nearest(again.data());
            }
        EXPECT_EQ(differences, 0) << "level " << i;
    }
}

// The same model written twice, and a model built twice, are the same bytes (a cache file is an
// output too).
TEST(StyleModel, ItsBytesAreTheSameEachTime) {
    const cv::Mat a = colourTexture({96, 72}, 12);
    std::vector<uint8_t> bytes[2];
    for (int k = 0; k < 2; ++k) {
        // The settings in storage that held other bytes before (their padding keeps them).
        alignas(AnalogyParams) unsigned char storage[sizeof(AnalogyParams)];
        std::memset(storage, k == 0 ? 0x00 : 0xa5, sizeof storage);
        const AnalogyParams* params = new (storage) AnalogyParams;
        StyleModel model(a, gaussianBlur(a), a.size(), *params);
        model.indexAllLevels();
        MemorySink sink;
        model.write(sink);
        bytes[k] = sink.bytes_;
    }
    EXPECT_TRUE(bytes[0] == bytes[1]);
}

TEST(StyleModel, DamagedBytesAreRefusedNotTrusted) {
    const cv::Mat a = colourTexture({96, 72}, 11);
    AnalogyParams params;
    params.levels = 2;
    StyleModel model(a, gaussianBlur(a), a.size(), params);
    model.indexAllLevels();
    MemorySink sink;
    model.write(sink);
    const std::vector<uint8_t> good = sink.bytes_;
    // Cut short anywhere: never a model.
    for (size_t cut : {size_t{0}, size_t{3}, good.size() / 3, good.size() / 2, good.size() - 1}) {
        std::vector<uint8_t> bytes(good.begin(), good.begin() + cut);
        MemorySource source(bytes);
        EXPECT_THROW(StyleModel::read(source), ModelFormatError) << "cut at " << cut;
    }
    // The structure mode, a level count and a matrix size out of range.
    for (size_t at : {size_t{0}, size_t{4}, size_t{8}}) {
        std::vector<uint8_t> bytes = good;
        bytes[at + 3] = 0x7f;
        MemorySource source(bytes);
        EXPECT_THROW(StyleModel::read(source), ModelFormatError) << "byte " << at + 3;
    }
}

TEST(StyleModel, ATargetTooSmallForItsLevelsIsNamed) {
    AnalogyParams params;
    params.levels = 5;
    try {
        levelsFor({40, 30}, params);
        FAIL() << "no error for 5 levels of a 40x30 target";
    } catch (const InputError& e) {
        EXPECT_EQ(e.subject, InputError::Subject::Target);
        EXPECT_NE(std::string(e.what()).find("40x30"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace analogies
