#include "engine/style_model_store.hpp"

#include "engine/content_hash.hpp"

namespace analogies {

uint64_t StyleModelKey::digest() const {
    ContentHash hash;
    hash.add(&kStyleModelFormat, sizeof kStyleModelFormat);
    hash.add(&pair_hash, sizeof pair_hash);
    const int32_t fields[] = {working_width, working_height, levels, pca_dims, ann_leaves};
    hash.add(fields, sizeof fields);
    hash.add(&ann_eps, sizeof ann_eps);
    hash.add(&structure, sizeof structure);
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
    return {pair_hash, working.width, working.height, levelsFor(target_size, params), params.pca_dims,
            params.ann_leaves, params.ann_eps, params.structure};
}

}  // namespace analogies
