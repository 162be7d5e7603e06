#include "ui/frame_renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/mode_map.hpp"

namespace analogies::ui {
namespace {

std::string readShader(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": shader not found");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

GLuint compile(GLenum type, const std::string& path) {
    const std::string source = readShader(path);
    const GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        throw std::runtime_error(path + ": " + log);
    }
    return shader;
}

}  // namespace

FrameRenderer::FrameRenderer(const std::string& shader_dir) {
    const GLuint vs = compile(GL_VERTEX_SHADER, shader_dir + "/frame.vert");
    const GLuint fs = compile(GL_FRAGMENT_SHADER, shader_dir + "/frame.frag");
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error(shader_dir + ": the frame shaders do not link");
    glGenVertexArrays(1, &vertex_array_);
    glGenTextures(kStreams, textures_);
    for (int stream = 0; stream < kStreams; ++stream) {
        glBindTexture(GL_TEXTURE_2D, textures_[stream]);
        // Frames and the detail are read between their pixels; modes and matches are values.
        const GLint filter = stream == Modes || stream == Source ? GL_NEAREST : GL_LINEAR;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
}

FrameRenderer::~FrameRenderer() {
    glDeleteTextures(kStreams, textures_);
    glDeleteVertexArrays(1, &vertex_array_);
    glDeleteProgram(program_);
}

void FrameRenderer::upload(Stream stream, const cv::Mat& image) {
    CV_Assert(stream == Input || stream == Output || stream == Modes);
    uploadTexture(stream, image);
}

void FrameRenderer::uploadMatches(const cv::Mat& source_xy, std::shared_ptr<const PaintingDetail> detail,
                                  float luminance_gain) {
    luminance_gain_ = luminance_gain;
    if (!detail || source_xy.empty()) {
        detail_.reset();
        return;
    }
    cv::Mat source_xy_f;
    source_xy.convertTo(source_xy_f, CV_32FC2);
    uploadTexture(Source, source_xy_f);
    detail_ = std::move(detail);
}

void FrameRenderer::uploadTexture(Stream stream, const cv::Mat& image) {
    if (image.empty()) return;
    GLint last_texture = 0, last_alignment = 0, last_row_length = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &last_texture);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &last_alignment);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &last_row_length);
    glBindTexture(GL_TEXTURE_2D, textures_[stream]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(image.step / image.elemSize()));
    const bool floats = image.depth() == CV_32F;
    const GLenum format = image.channels() == 3 ? GL_RGB : image.channels() == 2 ? GL_RG : GL_RED;
    const GLenum type = floats ? GL_FLOAT : GL_UNSIGNED_BYTE;
    const GLint internal = image.channels() == 3   ? (floats ? GL_RGB32F : GL_RGB8)
                           : image.channels() == 2 ? GL_RG32F
                                                   : GL_R8;
    if (sizes_[stream] != image.size()) {
        glTexImage2D(GL_TEXTURE_2D, 0, internal, image.cols, image.rows, 0, format, type, image.data);
        sizes_[stream] = image.size();
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.cols, image.rows, format, type, image.data);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, last_alignment);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, last_row_length);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(last_texture));
}

void FrameRenderer::draw(Stream stream, const PanelRect& r, int window_width, int window_height, float overlay) {
    if (sizes_[stream].area() == 0) return;
    const float x0 = 2.0f * r.x / window_width - 1.0f, x1 = 2.0f * (r.x + r.width) / window_width - 1.0f;
    const float y0 = 1.0f - 2.0f * (r.y + r.height) / window_height, y1 = 1.0f - 2.0f * r.y / window_height;
    glUseProgram(program_);
    glUniform4f(glGetUniformLocation(program_, "u_rect"), x0, y0, x1, y1);
    glUniform1f(glGetUniformLocation(program_, "u_overlay"), sizes_[Modes].area() > 0 ? overlay : 0.0f);
    std::array<GLfloat, 3 * kPixelModes> tints_rgb;
    for (int mode = 0; mode < kPixelModes; ++mode)
        for (int c = 0; c < 3; ++c) tints_rgb[3 * mode + c] = kPixelModeColoursBgr[mode][2 - c] / 255.0f;
    glUniform3fv(glGetUniformLocation(program_, "u_mode_tints"), kPixelModes, tints_rgb.data());
    // The detail where the output is drawn larger than its size and its matches are of its size.
    const bool with_detail = stream == Output && detail_ && sizes_[Source] == sizes_[Output] &&
                             (r.width > sizes_[Output].width || r.height > sizes_[Output].height);
    glUniform1i(glGetUniformLocation(program_, "u_with_detail"), with_detail);
    if (with_detail) {
        const double scale = std::max(static_cast<double>(r.width) / sizes_[Output].width,
                                      static_cast<double>(r.height) / sizes_[Output].height);
        std::shared_ptr<const PaintingDetail::Layer> layer = detail_->layerFor(scale);
        if (layer != layer_) uploadTexture(Detail, layer->bgr);
        layer_ = std::move(layer);
        glUniform2f(glGetUniformLocation(program_, "u_to_full"),
                    static_cast<float>(sizes_[Detail].width) / detail_->working().width,
                    static_cast<float>(sizes_[Detail].height) / detail_->working().height);
        glUniform1f(glGetUniformLocation(program_, "u_luminance_gain"), luminance_gain_);
    }
    const char* samplers[] = {"u_frame", "u_modes", "u_source", "u_detail"};
    const Stream bound[] = {stream, Modes, Source, Detail};
    for (int unit = 3; unit >= 0; --unit) {
        glUniform1i(glGetUniformLocation(program_, samplers[unit]), unit);
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, textures_[bound[unit]]);
    }
    glBindVertexArray(vertex_array_);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace analogies::ui
