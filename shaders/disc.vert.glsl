#version 330 core
// Instanced discs and rings: one quad per instance, expanded from the unit square.
// Used for fluid particles, wall joins, beads and the highlight rings of flagged particles.
layout(location = 0) in vec2 a_corner;            // (+-1, +-1)
layout(location = 1) in vec4 a_centre_radii_px;    // centre x, centre y, outer radius, inner radius (0 = filled)
layout(location = 2) in vec4 a_colour;

uniform vec2 u_viewport_px;

out vec2 v_offset_px;       // this fragment's offset from the disc centre [px]
flat out vec2 v_radii_px;   // outer, inner radius [px]
flat out vec4 v_colour;

void main() {
    // One extra pixel around the disc leaves room for the anti-aliased edge.
    float extent_px = a_centre_radii_px.z + 1.0;
    v_offset_px = a_corner * extent_px;
    vec2 position_px = a_centre_radii_px.xy + v_offset_px;
    vec2 ndc = vec2(position_px.x / u_viewport_px.x * 2.0 - 1.0,
                    1.0 - position_px.y / u_viewport_px.y * 2.0);
    gl_Position = vec4(ndc, 0.0, 1.0);
    v_radii_px = a_centre_radii_px.zw;
    v_colour = a_colour;
}
