#version 330 core
// Separable Gaussian (9 taps, sigma ~ 2 texels) with bilinear tap pairs: 5 fetches per pixel, one direction.
in vec2 v_uv;
out vec4 o_color;
uniform sampler2D u_src;
uniform vec2 u_step;
void main() {
  const float o1 = 1.3846153846, o2 = 3.2307692308;
  const float w0 = 0.2270270270, w1 = 0.3162162162, w2 = 0.0702702703;
  vec3 c = texture(u_src, v_uv).rgb * w0;
  c += (texture(u_src, v_uv + u_step * o1).rgb + texture(u_src, v_uv - u_step * o1).rgb) * w1;
  c += (texture(u_src, v_uv + u_step * o2).rgb + texture(u_src, v_uv - u_step * o2).rgb) * w2;
  o_color = vec4(c, 1.0);
}
