#include "engine/image_analogy.hpp"

#include "engine/temporal_synthesizer.hpp"

namespace analogies {

double AnalogyStats::coherentShare() const {
    long pixels = 0, coherent = 0;
    for (const LevelStats& l : levels) {
        pixels += l.pixels;
        coherent += l.coherent_pixels;
    }
    return pixels > 0 ? static_cast<double>(coherent) / pixels : 0.0;
}

// A still is synthesised as a clip's first frame, which prepares the example pair for it and
// synthesises the coarse levels while the finest level's index is still being built.
AnalogyResult synthesizeImage(const cv::Mat& a, const cv::Mat& a_prime, const cv::Mat& b,
                              const AnalogyParams& params, StyleModelStore* store) {
    TemporalParams still;
    still.analogy = params;
    TemporalSynthesizer synthesizer(a, a_prime, still, store);
    FrameResult frame = synthesizer.process(b);
    const FrameStats& s = frame.stats;
    return {frame.output, frame.source_map, {s.build_ms, s.model_loaded, s.synthesis_ms, s.total_ms, s.levels}};
}

}  // namespace analogies
