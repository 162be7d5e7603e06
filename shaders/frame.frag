#version 330 core
// A frame, optionally tinted by the search mode of each pixel (the mode texture holds the
// PixelMode as 0..3 in its red channel): first frame blue, full red, shortcut yellow, copy green.
uniform sampler2D u_frame;
uniform sampler2D u_modes;
uniform float u_overlay;  // 0: no overlay, 1: modes only
in vec2 v_uv;
out vec4 colour;

void main() {
    vec3 rgb = texture(u_frame, v_uv).bgr;  // frames are uploaded as OpenCV's BGR bytes
    int mode = int(texture(u_modes, v_uv).r * 255.0 + 0.5);
    vec3 tint = mode == 0 ? vec3(0.0, 0.3, 0.8)
              : mode == 1 ? vec3(0.86, 0.16, 0.16)
              : mode == 2 ? vec3(0.9, 0.82, 0.0)
              : vec3(0.24, 0.75, 0.24);
    colour = vec4(mix(rgb, tint, u_overlay), 1.0);
}
