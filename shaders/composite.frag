#version 330 core
// Motion blur along the per-pixel velocity (camera and objects, from the velocity buffer), bloom, exposure,
// tone mapping (ACES fit by Narkowicz 2015, or Reinhard on luminance) and sRGB encoding.
in vec2 v_uv;
out vec4 o_color;
uniform sampler2D u_scene, u_bloom, u_velocity;
uniform int u_bloom_on, u_motion_blur, u_blur_samples, u_tone_mapper;
uniform float u_bloom_strength, u_blur_strength, u_exposure;

vec3 aces(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 reinhard(vec3 c) {
  float l = dot(c, vec3(0.2126, 0.7152, 0.0722));
  return clamp(c / (1.0 + l), 0.0, 1.0);
}

vec3 to_srgb(vec3 c) {
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
  vec3 c = texture(u_scene, v_uv).rgb;
  if (u_motion_blur == 1) {
    vec2 vel = texture(u_velocity, v_uv).xy * u_blur_strength;
    float len = length(vel);
    if (len > 0.04) vel *= 0.04 / len;  // cap the smear at 4 % of the screen
    if (len > 0.0005) {
      vec3 acc = vec3(0.0);
      for (int i = 0; i < u_blur_samples; ++i) {
        float t = float(i) / float(u_blur_samples - 1) - 0.5;
        acc += texture(u_scene, v_uv - vel * t).rgb;
      }
      c = acc / float(u_blur_samples);
    }
  }
  if (u_bloom_on == 1) c += texture(u_bloom, v_uv).rgb * u_bloom_strength / max(u_exposure, 1e-4);
  c *= u_exposure;
  vec3 mapped = u_tone_mapper == 0 ? aces(c) : reinhard(c);
  o_color = vec4(to_srgb(mapped), 1.0);
}
