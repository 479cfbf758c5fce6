// The sky model: the sun's position from the time of day, and O'Neil's atmospheric scattering constants
// ("Accurate Atmospheric Scattering", GPU Gems 2, ch. 16) shared by the sky shader and the CPU-side sun colour.
// World frame: x east, y north, z up (the track's +x straight points east).
#pragma once
#include <Eigen/Core>

namespace apex {

struct SkyParams {
  float latitude_deg = 45.0f;
  float declination_deg = 12.0f;  ///< the sun's declination (late April / mid August)
  float kr = 0.0025f, km = 0.0010f, sun_brightness = 14.0f;
  float mie_g = 0.98f;  ///< asymmetry with cos = dot(sun, view dir): positive peaks towards the sun (O'Neil: -0.99 with the
                        ///< reversed view vector)
  Eigen::Vector3f wavelength{0.650f, 0.570f, 0.475f};  ///< [um] red, green, blue
  float inner_radius = 10.0f, outer_radius = 10.25f, scale_depth = 0.25f;
  float camera_height = 10.0002f;  ///< eye just above the ground (units of the inner radius)
};

struct SkyState {
  Eigen::Vector3f sun_dir{0, 0, 1};      ///< unit, towards the sun
  float sun_elevation = 0.0f;            ///< [rad]
  Eigen::Vector3f sun_color{1, 1, 1};    ///< HDR irradiance of the direct sun after the atmosphere (linear RGB)
  Eigen::Vector3f moon_color{0, 0, 0};   ///< faint blue night light along -sun_dir's mirror (keeps night readable)
  bool night = false;                    ///< sun below 4 deg: headlights on
  Eigen::Vector3f ambient_sky{0, 0, 0};  ///< mean sky radiance over the upper hemisphere (diffuse ambient)
  Eigen::Vector3f horizon{0, 0, 0};      ///< mean sky radiance at the horizon (aerial perspective, fog)
};

/// Single-scattered sky radiance seen along unit `dir` from the ground, O'Neil's SkyFromAtmosphere integral
/// (Rayleigh + Mie with the Henyey-Greenstein-type phase), the same sum the sky shader evaluates per pixel.
Eigen::Vector3f sky_radiance(const Eigen::Vector3f& dir, const Eigen::Vector3f& sun_dir, const SkyParams& p,
                             int samples = 5);

/// Sun direction for local solar time `hours` (0..24) at the params' latitude and declination.
Eigen::Vector3f sun_direction(float hours, const SkyParams& p = {});
/// O'Neil's scale function: optical depth (in scale-height units) of the atmosphere along a ray at cos(angle)
/// from the zenith, relative to the vertical.
float oneil_scale(float cos_angle, float scale_depth);
/// Sun direction, transmitted sun colour (Rayleigh + Mie extinction along the sun ray) and night flag.
SkyState sky_state(float hours, const SkyParams& p = {});

}  // namespace apex
