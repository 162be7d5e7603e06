// Where a synthesizer looks for a prepared style model before it builds one: a cache kept by the
// caller (on disk, in memory), asked by the key of what the model would be built from.
#pragma once
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "engine/params.hpp"
#include "engine/style_model.hpp"

namespace analogies {

// Bumped with every change to what StyleModel::write writes or to how a model is built: a model
// kept under another format is built again.
constexpr uint32_t kStyleModelFormat = 5;

// Everything a StyleModel is built from: the example pair's pixels and the settings that shape
// it (the working size stands for the pair's size, the target's and example_scale; the levels
// are the ones resolved for the target).
struct StyleModelKey {
    uint64_t pair_hash = 0;
    int32_t working_width = 0, working_height = 0;
    uint64_t model_settings = 0;  // modelSettingsDigest (engine/settings.hpp)

    bool operator==(const StyleModelKey& o) const {
        return pair_hash == o.pair_hash && working_width == o.working_width && working_height == o.working_height &&
               model_settings == o.model_settings;
    }
    bool operator!=(const StyleModelKey& o) const { return !(*this == o); }
    // One number for the whole key (a file name), the format included.
    uint64_t digest() const;
};
// A cache file holds the key as it is in memory, so no byte may be padding.
static_assert(sizeof(StyleModelKey) == 24, "StyleModelKey has padding bytes");

uint64_t pairHash(const cv::Mat& a, const cv::Mat& a_prime);
// The key of StyleModel(a, a_prime, target_size, params), with pair_hash = pairHash(a, a_prime).
// Throws InputError as that constructor would for the target's size.
StyleModelKey styleModelKey(uint64_t pair_hash, cv::Size example_size, cv::Size target_size,
                            const AnalogyParams& params);

class StyleModelStore {
public:
    virtual ~StyleModelStore() = default;
    // The model kept under this key, or null: none, or none that can be trusted.
    virtual std::unique_ptr<StyleModel> find(const StyleModelKey& key) = 0;
    // A model just built (every level indexed), to be found next time. Never throws.
    virtual void keep(const StyleModelKey& key, const StyleModel& model) = 0;
};

}  // namespace analogies
