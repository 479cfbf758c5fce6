#version 330 core
// Depth from the sun (orthographic light view).
in vec3 a_position;
uniform mat4 u_model, u_view_proj;
void main() { gl_Position = u_view_proj * u_model * vec4(a_position, 1.0); }
