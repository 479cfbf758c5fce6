#version 330 core
// O'Neil, "Accurate Atmospheric Scattering" (GPU Gems 2, ch. 16), SkyFromAtmosphere evaluated per pixel:
// single scattering by Rayleigh (1/lambda^4) and Mie particles along the view ray through a spherical shell,
// out-scattering from the scale() fit, Rayleigh phase 3/4 (1 + cos^2) and Mie's Henyey-Greenstein-type phase.
// Units: the planet's radius is u_inner_radius (10); z is up; the eye sits at u_camera_height.
in vec2 v_uv;
out vec4 o_color;
out vec2 o_velocity;
uniform mat4 u_inv_view_proj, u_prev_view_proj;
uniform vec3 u_sun_dir, u_inv_wavelength, u_sun_color, u_horizon, u_ambient_sky;
uniform float u_camera_height, u_inner_radius, u_outer_radius, u_kr_esun, u_km_esun, u_kr_4pi, u_km_4pi;
uniform float u_scale, u_scale_depth, u_scale_over_scale_depth, u_g;
uniform int u_samples, u_scattering;

float oneil_scale(float c) {
  float x = 1.0 - c;
  return u_scale_depth * exp(-0.00287 + x * (0.459 + x * (3.83 + x * (-6.80 + x * 5.25))));
}

vec3 scatter(vec3 d) {
  vec3 cam = vec3(0.0, 0.0, u_camera_height);
  float b = 2.0 * dot(cam, d);
  float c = dot(cam, cam) - u_outer_radius * u_outer_radius;
  float far = 0.5 * (-b + sqrt(max(b * b - 4.0 * c, 0.0)));
  float depth0 = exp(u_scale_over_scale_depth * (u_inner_radius - u_camera_height));
  float start_offset = depth0 * oneil_scale(dot(d, cam) / u_camera_height);
  float seg = far / float(u_samples);
  float scaled = seg * u_scale;
  vec3 p = cam + d * (0.5 * seg);
  vec3 front = vec3(0.0);
  for (int i = 0; i < u_samples; ++i) {
    float h = length(p);
    float depth = exp(u_scale_over_scale_depth * (u_inner_radius - h));
    float light_angle = dot(u_sun_dir, p) / h;
    float cam_angle = dot(d, p) / h;
    float sc = start_offset + depth * (oneil_scale(light_angle) - oneil_scale(cam_angle));
    front += exp(-min(sc, 80.0) * (u_inv_wavelength * u_kr_4pi + u_km_4pi)) * (depth * scaled);
    p += d * seg;
  }
  float cth = dot(u_sun_dir, d);
  float g2 = u_g * u_g;
  float phase_r = 0.75 * (1.0 + cth * cth);
  float phase_m = 1.5 * ((1.0 - g2) / (2.0 + g2)) * (1.0 + cth * cth) / pow(max(1.0 + g2 - 2.0 * u_g * cth, 1e-4), 1.5);
  return front * u_inv_wavelength * (u_kr_esun * phase_r) + front * (u_km_esun * phase_m);
}

void main() {
  vec4 w = u_inv_view_proj * vec4(v_uv * 2.0 - 1.0, 1.0, 1.0);
  vec3 d = normalize(w.xyz / w.w);
  vec3 up_d = normalize(vec3(d.xy, max(d.z, 0.0)));
  vec3 col;
  if (u_scattering == 1) {
    col = scatter(up_d);
  } else {
    col = mix(u_horizon, u_ambient_sky * 0.8, sqrt(clamp(up_d.z, 0.0, 1.0)));
  }
  // The sun's disc (0.53 deg across), limb-darkened; far brighter than the sky, so it blooms.
  float cs = dot(d, u_sun_dir);
  col += u_sun_color * 60.0 * smoothstep(0.99996, 0.99999, cs);
  col += vec3(0.004, 0.006, 0.012);  // night sky floor (airglow, starlight)
  // Below the horizon (seen past the terrain's edge): the ground darkens the horizon colour.
  if (d.z < 0.0) col = mix(col, u_horizon * 0.3, clamp(-d.z * 8.0, 0.0, 1.0));
  o_color = vec4(col, 1.0);
  vec4 prev = u_prev_view_proj * vec4(d, 0.0);
  vec2 cur_ndc = v_uv * 2.0 - 1.0;
  o_velocity = prev.w > 1e-4 ? (cur_ndc - prev.xy / prev.w) * 0.5 : vec2(0.0);
}
