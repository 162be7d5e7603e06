// Draws frames as textured quads with the GLSL program in shaders/ (OpenGL 3.3 core), one texture
// per stream, updated in place the way Dear ImGui's GL3 backend does it.
#pragma once
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "engine/detail_upsampler.hpp"
#include "ui/ui_state.hpp"

namespace analogies::ui {

class FrameRenderer {
public:
    enum Stream { Input = 0, Output = 1, Modes = 2, Source = 3, Detail = 4, kStreams = 5 };

    // Compiles shaders/frame.vert and frame.frag from `shader_dir`; throws std::runtime_error.
    explicit FrameRenderer(const std::string& shader_dir);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    // BGR 8-bit for Input / Output, CV_8U PixelMode values for Modes.
    void upload(Stream stream, const cv::Mat& image);
    // The Output frame's matches (its source map, CV_32SC2) and the painting's detail they read:
    // drawn larger than its size, the output adds that detail (upsampleWithDetail's rule, with
    // its luminance_gain). A null detail draws the output scaled up alone.
    void uploadMatches(const cv::Mat& source_xy, std::shared_ptr<const PaintingDetail> detail, float luminance_gain);
    // Draws `stream` into `rect` of a window `window_width` x `window_height`; overlay in [0, 1]
    // mixes in the mode colours.
    void draw(Stream stream, const PanelRect& rect, int window_width, int window_height, float overlay);

private:
    unsigned program_ = 0, vertex_array_ = 0;
    void uploadTexture(Stream stream, const cv::Mat& image);

    unsigned textures_[kStreams] = {};
    cv::Size sizes_[kStreams];
    std::shared_ptr<const PaintingDetail> detail_;
    std::shared_ptr<const PaintingDetail::Layer> layer_;  // the one in the Detail texture
    float luminance_gain_ = 0.0f;
};

}  // namespace analogies::ui
