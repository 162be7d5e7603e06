// Draws frames as textured quads with the GLSL program in shaders/ (OpenGL 3.3 core), one texture
// per stream, updated in place the way Dear ImGui's GL3 backend does it.
#pragma once
#include <opencv2/core.hpp>
#include <string>

#include "ui/ui_state.hpp"

namespace analogies::ui {

class FrameRenderer {
public:
    enum Stream { Input = 0, Output = 1, Modes = 2, kStreams = 3 };

    // Compiles shaders/frame.vert and frame.frag from `shader_dir`; throws std::runtime_error.
    explicit FrameRenderer(const std::string& shader_dir);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    // BGR 8-bit for Input / Output, CV_8U PixelMode values for Modes.
    void upload(Stream stream, const cv::Mat& image);
    // Draws `stream` into `rect` of a window `window_width` x `window_height`; overlay in [0, 1]
    // mixes in the mode colours.
    void draw(Stream stream, const PanelRect& rect, int window_width, int window_height, float overlay) const;

private:
    unsigned program_ = 0, vertex_array_ = 0;
    unsigned textures_[kStreams] = {};
    cv::Size sizes_[kStreams];
};

}  // namespace analogies::ui
