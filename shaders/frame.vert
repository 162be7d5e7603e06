#version 330 core
// One textured quad per panel; the panel's rectangle arrives in normalised device coordinates.
uniform vec4 u_rect;  // x0, y0, x1, y1
out vec2 v_uv;

void main() {
    // Two triangles from gl_VertexID: 0..5 -> the quad's corners.
    const vec2 corners[6] = vec2[6](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));
    vec2 c = corners[gl_VertexID];
    v_uv = vec2(c.x, 1.0 - c.y);  // images are stored top row first
    gl_Position = vec4(mix(u_rect.xy, u_rect.zw, c), 0.0, 1.0);
}
