#version 330 core
// Depth from the sun (orthographic light view); uv for alpha-tested (cut-out) materials.
in vec3 a_position;
in vec2 a_uv;
uniform mat4 u_model, u_view_proj;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = u_view_proj * u_model * vec4(a_position, 1.0);
}
