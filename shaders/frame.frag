#version 330 core
// A frame, with the painting's detail where it is drawn larger than its working size, optionally
// tinted by the search mode of each pixel.
// The detail is engine/detail_upsampler.cpp's, on the GPU: each drawn pixel adds A''s detail,
// read where the matches of its four nearest working pixels point, weighted bilinearly.
uniform sampler2D u_frame;
uniform sampler2D u_modes;    // PixelMode as 0..3 in the red channel
uniform sampler2D u_source;   // s(q) as (x, y) into A' at its working size (floats)
uniform sampler2D u_detail;   // A''s detail above its working size, BGR, at the output's scale
uniform vec3 u_mode_tints[4]; // RGB, indexed by PixelMode (io/mode_map.hpp's palette)
uniform float u_overlay;      // 0: no overlay, 1: modes only
uniform bool u_with_detail;
uniform vec2 u_to_full;          // the detail's size over A''s working size
uniform float u_luminance_gain;  // 0: the detail in colour; else its luminance, times this
in vec2 v_uv;
out vec4 colour;

vec3 paintingDetail() {
    ivec2 size = textureSize(u_source, 0);
    vec2 u = v_uv * vec2(size) - 0.5;  // read as it is past the border; only the neighbours clamp
    ivec2 q0 = ivec2(floor(u));
    vec2 f = u - floor(u);
    vec2 detail_size = vec2(textureSize(u_detail, 0));
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        ivec2 d = ivec2(i & 1, i >> 1);
        ivec2 q = clamp(q0 + d, ivec2(0), size - 1);
        float w = mix(1.0 - f.x, f.x, float(d.x)) * mix(1.0 - f.y, f.y, float(d.y));
        vec2 s = texelFetch(u_source, q, 0).xy;
        vec2 p = (s - vec2(q) + u + 0.5) * u_to_full;  // in A''s pixels, from its corner
        sum += w * texture(u_detail, p / detail_size).bgr;
    }
    if (u_luminance_gain > 0.0) return vec3(u_luminance_gain * dot(sum, vec3(0.299, 0.587, 0.114)));
    return sum;
}

void main() {
    vec3 rgb = texture(u_frame, v_uv).bgr;  // frames are uploaded as OpenCV's BGR bytes
    if (u_with_detail) rgb = clamp(rgb + paintingDetail() / 255.0, 0.0, 1.0);
    int mode = clamp(int(texture(u_modes, v_uv).r * 255.0 + 0.5), 0, 3);
    colour = vec4(mix(rgb, u_mode_tints[mode], u_overlay), 1.0);
}
