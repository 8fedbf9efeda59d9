#version 330 core
// Anti-aliasing in the shader: coverage falls linearly from 1 to 0 across the one pixel
// centred on the edge, so an edge pixel is exactly half covered at distance = radius.
in vec2 v_offset_px;
flat in vec2 v_radii_px;
flat in vec4 v_colour;

out vec4 o_colour;

void main() {
    float distance_px = length(v_offset_px);
    float coverage = clamp(v_radii_px.x + 0.5 - distance_px, 0.0, 1.0);
    if (v_radii_px.y > 0.0) {
        coverage *= clamp(distance_px - v_radii_px.y + 0.5, 0.0, 1.0);
    }
    if (coverage <= 0.0) {
        discard;
    }
    o_colour = vec4(v_colour.rgb, v_colour.a * coverage);
}
