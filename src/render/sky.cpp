#include "render/sky.h"

#include <algorithm>
#include <cmath>

namespace apex {

Eigen::Vector3f sun_direction(float hours, const SkyParams& p) {
  const float d2r = 3.14159265f / 180.0f;
  const float h = (hours - 12.0f) * 15.0f * d2r;  // hour angle, 15 deg per hour, 0 at solar noon
  const float phi = p.latitude_deg * d2r, dec = p.declination_deg * d2r;
  const Eigen::Vector3f v(-std::cos(dec) * std::sin(h),                                               // east
                          std::sin(dec) * std::cos(phi) - std::cos(dec) * std::cos(h) * std::sin(phi),  // north
                          std::sin(dec) * std::sin(phi) + std::cos(dec) * std::cos(h) * std::cos(phi)); // up
  return v.normalized();
}

float oneil_scale(float c, float scale_depth) {
  const float x = 1.0f - c;
  return scale_depth * std::exp(-0.00287f + x * (0.459f + x * (3.83f + x * (-6.80f + x * 5.25f))));
}

Eigen::Vector3f sky_radiance(const Eigen::Vector3f& dir_in, const Eigen::Vector3f& sun, const SkyParams& p,
                             int samples) {
  Eigen::Vector3f d = dir_in;
  d.z() = std::max(d.z(), 0.0f);
  d.normalize();
  const float pi = 3.14159265f;
  Eigen::Vector3f inv_wl;
  for (int k = 0; k < 3; ++k) inv_wl[k] = 1.0f / std::pow(p.wavelength[k], 4.0f);
  const float scale = 1.0f / (p.outer_radius - p.inner_radius), sosd = scale / p.scale_depth;
  const Eigen::Vector3f cam(0, 0, p.camera_height);
  const float b = 2.0f * cam.dot(d), c = cam.squaredNorm() - p.outer_radius * p.outer_radius;
  const float far = 0.5f * (-b + std::sqrt(std::max(b * b - 4.0f * c, 0.0f)));
  const float depth0 = std::exp(sosd * (p.inner_radius - p.camera_height));
  const float start_offset = depth0 * oneil_scale(d.dot(cam) / p.camera_height, p.scale_depth);
  const float seg = far / samples, scaled = seg * scale;
  Eigen::Vector3f pt = cam + d * (0.5f * seg), front(0, 0, 0);
  for (int i = 0; i < samples; ++i) {
    const float h = pt.norm();
    const float depth = std::exp(sosd * (p.inner_radius - h));
    const float light_angle = sun.dot(pt) / h, cam_angle = d.dot(pt) / h;
    const float scatter = start_offset + depth * (oneil_scale(light_angle, p.scale_depth) -
                                                  oneil_scale(cam_angle, p.scale_depth));
    for (int k = 0; k < 3; ++k)
      front[k] += std::exp(-std::min(scatter, 80.0f) * (inv_wl[k] * p.kr * 4 * pi + p.km * 4 * pi)) * depth * scaled;
    pt += d * seg;
  }
  const float cth = sun.dot(d), g = p.mie_g, g2 = g * g;
  const float phase_r = 0.75f * (1.0f + cth * cth);
  const float phase_m = 1.5f * ((1.0f - g2) / (2.0f + g2)) * (1.0f + cth * cth) /
                        std::pow(std::max(1.0f + g2 - 2.0f * g * cth, 1e-4f), 1.5f);
  return front.cwiseProduct(inv_wl) * (p.kr * p.sun_brightness * phase_r) +
         front * (p.km * p.sun_brightness * phase_m);
}

SkyState sky_state(float hours, const SkyParams& p) {
  SkyState s;
  s.sun_dir = sun_direction(hours, p);
  s.sun_elevation = std::asin(std::clamp(s.sun_dir.z(), -1.0f, 1.0f));
  // Extinction along the sun ray from the ground, as the sky shader's out-scattering term: the optical depth is
  // scale(cos zenith) at the ground's density (1), times 4 pi (Kr / lambda^4 + Km).
  const float c = std::max(s.sun_dir.z(), 0.0f);
  const float depth = oneil_scale(c, p.scale_depth) / p.scale_depth;  // relative to the vertical
  const float four_pi = 4.0f * 3.14159265f;
  for (int k = 0; k < 3; ++k) {
    const float inv_l4 = 1.0f / std::pow(p.wavelength[k], 4.0f);
    const float tau = depth * p.scale_depth * (four_pi * p.kr * inv_l4 + four_pi * p.km) * 2.2f;
    s.sun_color[k] = 3.2f * std::exp(-tau);
  }
  // Below the horizon the sun fades out over 4 degrees (the disc and the bent rays near the horizon).
  const float fade = std::clamp((s.sun_elevation + 0.02f) / 0.09f, 0.0f, 1.0f);
  s.sun_color *= fade;
  s.night = s.sun_elevation < 4.0f * 3.14159265f / 180.0f;
  const float moon = std::clamp(-s.sun_elevation / 0.2f, 0.0f, 1.0f);
  s.moon_color = moon * Eigen::Vector3f(0.025f, 0.035f, 0.06f);
  // Ambient: the sky integral at the zenith, 45 deg up and at the horizon in eight azimuths; plus a night floor.
  Eigen::Vector3f up(0, 0, 0), hor(0, 0, 0);
  for (int a = 0; a < 8; ++a) {
    const float az = a * 3.14159265f / 4;
    up += sky_radiance(Eigen::Vector3f(std::cos(az), std::sin(az), 1.0f).normalized(), s.sun_dir, p, 4);
    hor += sky_radiance(Eigen::Vector3f(std::cos(az), std::sin(az), 0.05f).normalized(), s.sun_dir, p, 4);
  }
  const Eigen::Vector3f zen = sky_radiance(Eigen::Vector3f(0, 0, 1), s.sun_dir, p, 4);
  const Eigen::Vector3f night_floor(0.004f, 0.006f, 0.012f);
  s.ambient_sky = (up / 8 + zen) * 0.5f + night_floor;
  s.horizon = hor / 8 + night_floor;
  return s;
}

}  // namespace apex
