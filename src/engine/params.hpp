// Parameters of Image Analogies synthesis, with the defaults of docs/ALGORITHM.md section 1.
#pragma once

namespace analogies {

enum class ColorMode {
    Style,      // B'(q) takes the full colour of A'(s(q)): painterly styles, texture-by-numbers
    Luminance,  // B'(q) takes Y from A'(s(q)) and I, Q from B(q): learned filters (blur, emboss)
};

// Where the global candidate p_app of BestMatch comes from at the finest level of a video frame
// after a shot's first (its full and shortcut searches); first frames and stills use the walk.
enum class FinestCandidate {
    Ann,      // the ANN walk (docs/ALGORITHM.md section 1)
    Coarser,  // the coarser level's match, upsampled: no walk (docs/DEPARTURES.md)
};

// How much of B's own structure is carried into B' (engine/structure.hpp).
enum class StructureMode {
    Off,   // the paper's method
    On,    // local tone, B's shapes weighted up, kappa falling at B's edges (docs/DEPARTURES.md)
    Flat,  // as On, with B's faint texture (grain, grass) smoothed away first and its edges kept:
           // for paintings of flat tones, where B's grain would read as the painting's texture
};
inline bool carriesStructure(StructureMode mode) { return mode != StructureMode::Off; }

struct AnalogyParams {
    float kappa = 2.0f;  // coherence bias; 0 for filters, 2-15 for textures and styles
    int levels = 0;      // pyramid levels; 0 = as many as keep the coarsest short side >= 24 px, at most 5
    ColorMode color = ColorMode::Style;
    int pca_dims = 16;     // dimensions the ANN index searches in
    float ann_eps = 4.0f;  // FLANN's approximation: a match within (1 + eps) of the true distance
    int ann_leaves = 32;   // leaves the ANN walk reads at most per query; 0: no limit
    FinestCandidate finest_candidate = FinestCandidate::Ann;
    bool remap_luminance = true;  // match A's luminance statistics to B's before building features
    float example_scale = 1.5f;   // example pair's working size: long side at most this times B's
    StructureMode structure = StructureMode::Off;
    // The synthesizer's workers (engine/workers.hpp); 0: every core. The output does not depend on it.
    int threads = 0;
};

// Levels run from 1 (coarsest) to L (finest); the kappa term halves at each coarser level.
inline float coherenceFactor(float kappa, int level, int levels) {
    float scale = 1.0f;
    for (int l = level; l < levels; ++l) scale *= 0.5f;
    return 1.0f + scale * kappa;
}

}  // namespace analogies
