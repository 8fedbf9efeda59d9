#version 330 core
// Edges of these triangles are smoothed by multisampling (the headless target is 4x MSAA).
in vec4 v_colour;
out vec4 o_colour;

void main() {
    o_colour = v_colour;
}
