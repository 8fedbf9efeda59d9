#version 330 core
// Anti-aliasing in the shader, as for the discs: coverage falls linearly from 1 to 0 across the pixel centred on
// each edge of a segment (|offset| = half extent); plain triangles have no edge within reach (coverage 1).
in vec4 v_colour;
in vec2 v_offset_px;
flat in vec2 v_half_px;
out vec4 o_colour;

void main() {
    vec2 coverage2 = clamp(v_half_px + 0.5 - abs(v_offset_px), 0.0, 1.0);
    float coverage = coverage2.x * coverage2.y;
    if (coverage <= 0.0) {
        discard;
    }
    o_colour = vec4(v_colour.rgb, v_colour.a * coverage);
}
