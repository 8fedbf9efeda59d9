#version 330 core
// The atlas is rasterised at the exact pixel size drawn and quads sit on whole pixels,
// so each texel maps to one pixel and the glyphs stay crisp; stb_truetype's coverage is the alpha.
in vec2 v_uv;

uniform sampler2D u_atlas;
uniform vec4 u_colour;

out vec4 o_colour;

void main() {
    float coverage = texture(u_atlas, v_uv).r;
    o_colour = vec4(u_colour.rgb, u_colour.a * coverage);
}
