#version 330 core
// Solid-coloured triangles (wall band segments, torn bonds, plates, colour bar, scale bar, tick marks).
// Positions arrive in image pixels, origin top-left, y down (the CPU side lays out everything in pixels).
layout(location = 0) in vec2 a_position_px;
layout(location = 1) in vec4 a_colour;
layout(location = 2) in vec4 a_edge_px;   // offset across and along a segment, its half width and half length

uniform vec2 u_viewport_px;   // framebuffer width, height

out vec4 v_colour;
out vec2 v_offset_px;
flat out vec2 v_half_px;

void main() {
    vec2 ndc = vec2(a_position_px.x / u_viewport_px.x * 2.0 - 1.0,
                    1.0 - a_position_px.y / u_viewport_px.y * 2.0);
    gl_Position = vec4(ndc, 0.0, 1.0);
    v_colour = a_colour;
    v_offset_px = a_edge_px.xy;
    v_half_px = a_edge_px.zw;
}
