#include "engine/style_model_store.hpp"

#include "engine/content_hash.hpp"
#include "engine/settings.hpp"

namespace analogies {

uint64_t StyleModelKey::digest() const {
    ContentHash hash;
    hash.add(&kStyleModelFormat, sizeof kStyleModelFormat);
    hash.add(&pair_hash, sizeof pair_hash);
    const int32_t size[] = {working_width, working_height};
    hash.add(size, sizeof size);
    hash.add(&model_settings, sizeof model_settings);
    return hash.value();
}

uint64_t pairHash(const cv::Mat& a, const cv::Mat& a_prime) {
    ContentHash hash;
    hash.addMat(a);
    hash.addMat(a_prime);
    return hash.value();
}

StyleModelKey styleModelKey(uint64_t pair_hash, cv::Size example_size, cv::Size target_size,
                            const AnalogyParams& params) {
    const cv::Size working = workingSizeFor(example_size, target_size, params.example_scale);
    TemporalParams resolved;
    resolved.analogy = params;
    resolved.analogy.levels = levelsFor(target_size, params);
    return {pair_hash, working.width, working.height, modelSettingsDigest(resolved)};
}

}  // namespace analogies
