#version 330 core
// Cut-out materials (trees, fences: texels with alpha below one half) cast the shadow of what is drawn.
in vec2 v_uv;
uniform sampler2D u_albedo;
uniform int u_alpha_test;
void main() {
  if (u_alpha_test == 1 && texture(u_albedo, v_uv).a < 0.5) discard;
}
