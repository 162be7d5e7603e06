#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/temporal_synthesizer.hpp"
#include "style/style_cache.hpp"
#include "support/test_data.hpp"

namespace fs = std::filesystem;

namespace analogies {
namespace {

struct Clip {
    cv::Mat a, a_prime;
    std::vector<cv::Mat> frames;
};

// A small pair and three frames of a slow pan, all made here.
Clip smallClip() {
    Clip c;
    cv::cvtColor(test::randomTexture({120, 90}, 21), c.a, cv::COLOR_GRAY2BGR);
    cv::GaussianBlur(c.a, c.a_prime, {5, 5}, 1.5);
    cv::Mat scene;
    cv::cvtColor(test::randomTexture({110, 80}, 22), scene, cv::COLOR_GRAY2BGR);
    cv::GaussianBlur(scene, scene, {3, 3}, 1.0);
    for (int t = 0; t < 3; ++t) c.frames.push_back(scene(cv::Rect(t, t, 96, 72)).clone());
    return c;
}

// A fresh folder under the build's temporary space, removed at the end.
class CacheFolder {
public:
    CacheFolder() : path_(fs::temp_directory_path() / ("style-cache-test-" + std::to_string(::getpid()) + "-" +
                                                       std::to_string(counter_++))) {
        fs::remove_all(path_);
    }
    ~CacheFolder() { fs::remove_all(path_); }
    std::string str() const { return path_.string(); }
    std::vector<fs::path> models() const {
        std::vector<fs::path> found;
        if (fs::exists(path_))
            for (const auto& e : fs::directory_iterator(path_))
                if (e.path().extension() == ".model") found.push_back(e.path());
        return found;
    }

private:
    static inline int counter_ = 0;
    fs::path path_;
};

struct Synthesis {
    std::vector<cv::Mat> outputs;
    bool loaded = false;
};

Synthesis synthesize(const Clip& c, StyleModelStore* store) {
    TemporalSynthesizer synthesizer(c.a, c.a_prime, TemporalParams(), store);
    Synthesis run;
    for (const cv::Mat& frame : c.frames) {
        FrameResult r = synthesizer.process(frame);
        if (r.stats.frame == 0) run.loaded = r.stats.model_loaded;
        run.outputs.push_back(r.output);
    }
    return run;
}

void expectSameOutputs(const Synthesis& a, const Synthesis& b) {
    ASSERT_EQ(a.outputs.size(), b.outputs.size());
    for (size_t t = 0; t < a.outputs.size(); ++t)
        EXPECT_EQ(cv::norm(a.outputs[t], b.outputs[t], cv::NORM_INF), 0.0) << "frame " << t;
}

void flipByte(const fs::path& file, std::streamoff at) {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(at);
    const char c = static_cast<char>(f.get());
    f.seekp(at);
    f.put(static_cast<char>(c ^ 0x5a));
}

// Sets an environment variable for a scope (unset: nullptr), and puts back what was there.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        const char* old = std::getenv(name);
        if (old) old_ = old;
        value ? setenv(name, value, 1) : unsetenv(name);
    }
    ~ScopedEnv() { old_ ? setenv(name_, old_->c_str(), 1) : unsetenv(name_); }

private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST(StyleCache, TheDefaultFolderIgnoresARelativeXdgCacheHome) {
    const ScopedEnv own("ANALOGIES_CACHE", nullptr), home("HOME", "/home/someone");
    {
        const ScopedEnv xdg("XDG_CACHE_HOME", "relative/cache");
        EXPECT_EQ(StyleCache::defaultFolder(), "/home/someone/.cache/analogies");
    }
    const ScopedEnv xdg("XDG_CACHE_HOME", "/var/cache/someone");
    EXPECT_EQ(StyleCache::defaultFolder(), "/var/cache/someone/analogies");
}

TEST(StyleCache, AModelKeptIsFoundAndSynthesisesTheSameFrames) {
    const Clip clip = smallClip();
    CacheFolder folder;
    std::vector<std::string> notes;
    StyleCache cache(folder.str(), [&](const std::string& n) { notes.push_back(n); });
    const Synthesis without = synthesize(clip, nullptr);
    const Synthesis first = synthesize(clip, &cache);
    EXPECT_FALSE(first.loaded);
    ASSERT_EQ(folder.models().size(), 1u);
    const Synthesis second = synthesize(clip, &cache);
    EXPECT_TRUE(second.loaded);
    expectSameOutputs(without, first);
    expectSameOutputs(without, second);
    EXPECT_TRUE(notes.empty()) << notes.front();
}

TEST(StyleCache, AnotherPairOrSettingIsAnotherModel) {
    const Clip clip = smallClip();
    Clip other = clip;
    other.a_prime = cv::Mat(255 - clip.a_prime);  // a new buffer: the copy shares clip's
    CacheFolder folder;
    StyleCache cache(folder.str(), [](const std::string&) {});
    synthesize(clip, &cache);
    EXPECT_FALSE(synthesize(other, &cache).loaded);
    TemporalParams params;
    params.analogy.pca_dims = 12;
    TemporalSynthesizer synthesizer(clip.a, clip.a_prime, params, &cache);
    EXPECT_FALSE(synthesizer.process(clip.frames[0]).stats.model_loaded);
    EXPECT_EQ(folder.models().size(), 3u);
}

// Damage anywhere, a file cut short, another format, or another key's file under this key's
// name: each is said, built again, and replaced; the frames are the same as without a cache.
TEST(StyleCache, ADamagedOrForeignFileIsRebuiltNeverTrusted) {
    const Clip clip = smallClip();
    const Synthesis reference = synthesize(clip, nullptr);
    CacheFolder folder;
    std::vector<std::string> notes;
    StyleCache cache(folder.str(), [&](const std::string& n) { notes.push_back(n); });
    synthesize(clip, &cache);
    const fs::path file = folder.models().at(0);
    const auto size = static_cast<std::streamoff>(fs::file_size(file));

    struct Harm {
        const char* name;
        std::function<void()> apply;
        const char* said;
    };
    const std::vector<Harm> harms = {
        {"a byte in the middle", [&] { flipByte(file, size / 2); }, "checksum"},
        {"a byte of the tree's sizes", [&] { flipByte(file, 60); }, "damaged"},
        {"cut short", [&] { fs::resize_file(file, static_cast<uintmax_t>(size - 100)); }, "size is wrong"},
        {"another model format", [&] { flipByte(file, 12); }, "another version"},
        {"another key", [&] { flipByte(file, 20); }, "another style"},
        {"empty", [&] { fs::resize_file(file, 0); }, "not a style model"},
    };
    for (const Harm& harm : harms) {
        SCOPED_TRACE(harm.name);
        harm.apply();
        notes.clear();
        const Synthesis run = synthesize(clip, &cache);
        EXPECT_FALSE(run.loaded);
        ASSERT_EQ(notes.size(), 1u);
        EXPECT_NE(notes[0].find(file.string()), std::string::npos) << notes[0];
        EXPECT_NE(notes[0].find(harm.said), std::string::npos) << notes[0];
        expectSameOutputs(reference, run);
        EXPECT_TRUE(synthesize(clip, &cache).loaded) << "the rebuilt model was not kept";
    }
}

TEST(StyleCache, ModelsUsedLongestAgoGoBeyondTheBudget) {
    const Clip clip = smallClip();
    Clip other = clip;
    other.a_prime = cv::Mat(255 - clip.a_prime);  // a new buffer: the copy shares clip's
    CacheFolder folder;
    StyleCache cache(folder.str(), [](const std::string&) {}, 1);  // room for the newest only
    synthesize(clip, &cache);
    synthesize(other, &cache);
    ASSERT_EQ(folder.models().size(), 1u);
    EXPECT_TRUE(synthesize(other, &cache).loaded);
    EXPECT_FALSE(synthesize(clip, &cache).loaded);
}

TEST(StyleCache, AFolderThatCannotBeWrittenIsSaidOnceAndSynthesisGoesOn) {
    const Clip clip = smallClip();
    CacheFolder parent;
    fs::create_directories(parent.str());
    const std::string blocked = parent.str() + "/not-a-folder";
    std::ofstream(blocked) << "a file where the cache folder should be";
    std::vector<std::string> notes;
    StyleCache cache(blocked + "/cache", [&](const std::string& n) { notes.push_back(n); });
    const Synthesis reference = synthesize(clip, nullptr);
    expectSameOutputs(reference, synthesize(clip, &cache));
    expectSameOutputs(reference, synthesize(clip, &cache));
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find(blocked), std::string::npos) << notes[0];
}

// A folder made for the cache is private; one that existed (the user's own, named by
// --style-cache) keeps its mode.
TEST(StyleCache, OnlyAFolderItMadeIsMadePrivate) {
    const Clip clip = smallClip();
    CacheFolder made, existing;
    fs::create_directories(existing.str());
    fs::permissions(existing.str(), fs::perms(0755));
    for (const CacheFolder* folder : {&made, &existing}) {
        StyleCache cache(folder->str(), [](const std::string&) {});
        synthesize(clip, &cache);
        ASSERT_EQ(folder->models().size(), 1u);
    }
    EXPECT_EQ(fs::status(made.str()).permissions() & fs::perms::all, fs::perms(0700));
    EXPECT_EQ(fs::status(existing.str()).permissions() & fs::perms::all, fs::perms(0755));
}

TEST(StyleCache, PartialFilesOfKilledRunsAreRemoved) {
    const Clip clip = smallClip();
    CacheFolder folder;
    fs::create_directories(folder.str());
    // A pid that is not running: the kernel's pid_max is below 2^22.
    const fs::path dead = fs::path(folder.str()) / ".style-0123456789abcdef.partial-4999999-abcdef.model";
    std::ofstream(dead) << "half a model";
    StyleCache cache(folder.str(), [](const std::string&) {});
    synthesize(clip, &cache);
    EXPECT_FALSE(fs::exists(dead));
}

}  // namespace
}  // namespace analogies
