#include "ui/frame_renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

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
    for (GLuint t : textures_) {
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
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
    if (image.empty()) return;
    GLint last_texture = 0, last_alignment = 0, last_row_length = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &last_texture);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &last_alignment);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &last_row_length);
    glBindTexture(GL_TEXTURE_2D, textures_[stream]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(image.step / image.elemSize()));
    const GLenum format = image.channels() == 3 ? GL_RGB : GL_RED;
    const GLint internal = image.channels() == 3 ? GL_RGB8 : GL_R8;
    if (sizes_[stream] != image.size()) {
        glTexImage2D(GL_TEXTURE_2D, 0, internal, image.cols, image.rows, 0, format, GL_UNSIGNED_BYTE, image.data);
        sizes_[stream] = image.size();
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.cols, image.rows, format, GL_UNSIGNED_BYTE, image.data);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, last_alignment);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, last_row_length);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(last_texture));
}

void FrameRenderer::draw(Stream stream, const PanelRect& r, int window_width, int window_height, float overlay) const {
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
    glUniform1i(glGetUniformLocation(program_, "u_frame"), 0);
    glUniform1i(glGetUniformLocation(program_, "u_modes"), 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, textures_[Modes]);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, textures_[stream]);
    glBindVertexArray(vertex_array_);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace analogies::ui
