#version 330 core
// Surface lighting: sun (with PCF shadow map) + night moonlight + sky ambient (hemisphere), normal maps with
// per-vertex tangents, Blinn-Phong specular normalised by roughness, environment-cube reflections with Schlick
// Fresnel for car paint and glass, emissive lamps, headlight spot, aerial perspective towards the horizon colour.
in vec3 v_world;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv;
in vec4 v_clip;
in vec4 v_prev_clip;
out vec4 o_color;
out vec2 o_velocity;

uniform sampler2D u_albedo, u_normal_map;
uniform sampler2DShadow u_shadow_map;
uniform samplerCube u_env;
uniform vec4 u_base_color;
uniform float u_roughness;
uniform int u_kind;  // 0 opaque, 1 paint, 2 glass, 3 headlight, 4 taillight
uniform int u_alpha_test;  // 1: a cut-out texture (trees, fences): texels with alpha below one half are not drawn
uniform int u_has_normal_map, u_shadows, u_reflections, u_env_pass, u_headlights, u_braking, u_is_car;
uniform float u_env_max_lod;
uniform vec3 u_eye, u_sun_dir, u_sun_color, u_moon_color, u_ambient_sky, u_horizon;
uniform vec3 u_head_pos, u_head_dir;
uniform mat4 u_light_view_proj;
uniform float u_alpha = 1.0;  // < 1: the ghost car, blended over the scene
// The height-map terrain (u_splat 1): four layers blended by slope and height instead of u_albedo.
uniform int u_splat;
uniform sampler2D u_splat_grass, u_splat_dirt, u_splat_rock, u_splat_snow;
uniform vec2 u_splat_z;  // [m] the terrain's lowest and highest sample

vec3 splat_albedo(vec3 n) {
  // Each layer at two scales (4 m and 23 m tiles) so that the repeat does not show; rock on slopes steeper than
  // ~25 degrees, dirt in the lowest fifth of the terrain's height range, snow in its top tenth, grass elsewhere.
  vec2 a = v_world.xy / 4.0, b = v_world.xy / 23.0;
  vec3 grass = texture(u_splat_grass, a).rgb * texture(u_splat_grass, b).rgb * 1.6;
  vec3 dirt = texture(u_splat_dirt, a).rgb * texture(u_splat_dirt, b).rgb * 1.6;
  vec3 rock = texture(u_splat_rock, a * 0.5).rgb * texture(u_splat_rock, b).rgb * 1.8;
  vec3 snow = texture(u_splat_snow, a).rgb;
  float h = clamp((v_world.z - u_splat_z.x) / max(u_splat_z.y - u_splat_z.x, 1e-3), 0.0, 1.0);
  float slope = 1.0 - n.z;
  float w_rock = smoothstep(0.07, 0.13, slope);
  float w_snow = smoothstep(0.88, 0.94, h) * (1.0 - w_rock);
  float w_dirt = smoothstep(0.22, 0.08, h) * (1.0 - w_rock) * (1.0 - w_snow);
  float w_grass = max(1.0 - w_rock - w_snow - w_dirt, 0.0);
  return grass * w_grass + dirt * w_dirt + rock * w_rock + snow * w_snow;
}

float shadow_factor(vec3 n) {
  if (u_shadows == 0) return 1.0;
  vec4 l = u_light_view_proj * vec4(v_world + n * 0.04, 1.0);
  vec3 p = l.xyz / l.w * 0.5 + 0.5;
  if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) return 1.0;
  vec2 texel = 1.0 / vec2(textureSize(u_shadow_map, 0));
  float s = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) s += texture(u_shadow_map, vec3(p.xy + vec2(x, y) * texel * 1.2, p.z - 0.0005));
  return s / 9.0;
}

void main() {
  vec4 tex = texture(u_albedo, v_uv);
  if (u_alpha_test == 1 && tex.a < 0.5) discard;
  vec3 albedo = tex.rgb * u_base_color.rgb;
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  if (u_splat == 1) albedo = splat_albedo(n);
  if (u_has_normal_map == 1) {
    vec3 t = normalize(v_tangent.xyz - n * dot(n, v_tangent.xyz));
    vec3 b = cross(n, t) * v_tangent.w;
    vec3 tn = texture(u_normal_map, v_uv).xyz * 2.0 - 1.0;
    n = normalize(mat3(t, b, n) * tn);
  }
  vec3 v = normalize(u_eye - v_world);
  float dist = length(u_eye - v_world);
  vec3 l = u_sun_dir;
  float ndl = max(dot(n, l), 0.0);
  float sh = ndl > 0.0 ? shadow_factor(normalize(v_normal)) : 0.0;
  float r = clamp(u_roughness, 0.03, 1.0);
  float shininess = 2.0 / (r * r * r * r) - 2.0;
  vec3 h = normalize(l + v);
  float ndv = max(dot(n, v), 1e-3);
  float f0 = (u_kind == 1 || u_kind == 2) ? 0.05 : 0.03;
  float fres = f0 + (1.0 - f0) * pow(1.0 - ndv, 5.0);
  float spec = (shininess + 8.0) / 25.13 * pow(max(dot(n, h), 0.0), shininess) * (f0 + (1.0 - f0) * pow(1.0 - max(dot(h, v), 0.0), 5.0));
  vec3 sun = u_sun_color * ndl * sh;
  // Moonlight from overhead-ish, fixed: enough to read shapes at night.
  vec3 moon = u_moon_color * max(dot(n, normalize(vec3(0.3, 0.2, 1.0))), 0.0);
  vec3 ambient = mix(u_ambient_sky * 0.35, u_ambient_sky, 0.5 + 0.5 * n.z);
  vec3 color = albedo * (sun + moon + ambient) + sun * spec;

  if (u_headlights == 1 && u_is_car == 0) {
    vec3 d = v_world - u_head_pos;
    float dl = length(d);
    // A beam concentrated on its axis (aimed a few degrees down), so the road 10-40 m ahead is lit and the
    // road just in front of the bumper is not blown out; inverse-square falloff.
    float c = max(dot(d / dl, u_head_dir), 0.0);
    float cone = pow(c, 30.0) * smoothstep(0.5, 0.7, c);
    float lit = max(dot(n, -d / dl), 0.0);
    color += albedo * vec3(1.0, 0.95, 0.85) * 200.0 * cone * lit / (1.0 + dl * dl);
  }
  if (u_kind == 1 || u_kind == 2) {
    vec3 refl = u_ambient_sky;
    if (u_reflections == 1) {
      vec3 rd = reflect(-v, n);
      refl = textureLod(u_env, rd, r * u_env_max_lod).rgb;
    }
    // Clear coat over the paint: Fresnel-weighted mirror; glass mostly reflection.
    color = mix(color, refl, u_kind == 2 ? max(fres, 0.12) : fres * 0.9 + 0.03);
  }
  if (u_kind == 3) color += albedo * (u_headlights == 1 ? 30.0 : 0.6);
  if (u_kind == 4) color += albedo * ((u_headlights == 1 ? 3.0 : 0.2) + (u_braking == 1 ? 6.0 : 0.0));
  if (u_env_pass == 0) {
    float fog = 1.0 - exp(-dist / 2500.0);
    color = mix(color, u_horizon, fog);
  }
  o_color = vec4(max(color, vec3(0.0)), u_alpha);
  o_velocity = (v_clip.xy / v_clip.w - v_prev_clip.xy / v_prev_clip.w) * 0.5;
}
