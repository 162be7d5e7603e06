#version 330 core
// A frame, optionally tinted by the search mode of each pixel (the mode texture holds the
// PixelMode as 0..3 in its red channel) in the colours of u_mode_tints (io/mode_map.hpp's palette).
uniform sampler2D u_frame;
uniform sampler2D u_modes;
uniform vec3 u_mode_tints[4];  // RGB, indexed by PixelMode
uniform float u_overlay;       // 0: no overlay, 1: modes only
in vec2 v_uv;
out vec4 colour;

void main() {
    vec3 rgb = texture(u_frame, v_uv).bgr;  // frames are uploaded as OpenCV's BGR bytes
    int mode = clamp(int(texture(u_modes, v_uv).r * 255.0 + 0.5), 0, 3);
    colour = vec4(mix(rgb, u_mode_tints[mode], u_overlay), 1.0);
}
