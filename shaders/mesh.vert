#version 330 core
// Track and car vertices: world position, TBN basis, and this and last frame's clip positions for the velocity
// buffer (camera and object motion blur).
in vec3 a_position;
in vec3 a_normal;
in vec2 a_uv;
in vec4 a_tangent;
uniform mat4 u_model, u_prev_model, u_view_proj, u_prev_view_proj;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv;
out vec4 v_clip;
out vec4 v_prev_clip;
void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  mat3 m = mat3(u_model);  // rotation and uniform scale only
  v_world = w.xyz;
  v_normal = normalize(m * a_normal);
  v_tangent = vec4(normalize(m * a_tangent.xyz), a_tangent.w);
  v_uv = a_uv;
  v_clip = u_view_proj * w;
  v_prev_clip = u_prev_view_proj * (u_prev_model * vec4(a_position, 1.0));
  gl_Position = v_clip;
}
