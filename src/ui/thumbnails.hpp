// The gallery's thumbnails as OpenGL textures, uploaded once and freed with the window; an id is
// what ImGui::Image takes (its GL3 backend reads ImTextureID as the texture name).
#pragma once
#include <opencv2/core.hpp>
#include <vector>

namespace analogies::ui {

class Thumbnails {
public:
    Thumbnails() = default;
    ~Thumbnails();
    Thumbnails(const Thumbnails&) = delete;
    Thumbnails& operator=(const Thumbnails&) = delete;

    // A BGR 8-bit image as a new texture; returns its name.
    unsigned add(const cv::Mat& image);

private:
    std::vector<unsigned> textures_;
};

}  // namespace analogies::ui
