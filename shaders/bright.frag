#version 330 core
// Bloom bright pass at half resolution: a 4-tap box down-sample, then the part of the exposed luminance above
// the threshold (soft knee), keeping the colour.
in vec2 v_uv;
out vec4 o_color;
uniform sampler2D u_src;
uniform float u_threshold, u_exposure;
uniform vec2 u_texel;
void main() {
  vec3 c = 0.25 * (texture(u_src, v_uv + u_texel * vec2(-0.5, -0.5)).rgb + texture(u_src, v_uv + u_texel * vec2(0.5, -0.5)).rgb +
                   texture(u_src, v_uv + u_texel * vec2(-0.5, 0.5)).rgb + texture(u_src, v_uv + u_texel * vec2(0.5, 0.5)).rgb);
  c = min(c * u_exposure, vec3(200.0));
  float lum = dot(c, vec3(0.2126, 0.7152, 0.0722));
  float knee = 0.5 * u_threshold;
  float soft = clamp(lum - u_threshold + knee, 0.0, 2.0 * knee);
  soft = soft * soft / (4.0 * knee + 1e-5);
  float w = max(soft, lum - u_threshold) / max(lum, 1e-5);
  o_color = vec4(c * w, 1.0);
}
