// Frame order: sun shadow map -> environment cube (every reflection_interval frames) -> HDR scene (sky, track,
// car; colour + velocity + depth) -> post (bright pass, Gaussian bloom, motion blur, tone map, sRGB) -> the
// rear-view mirror (its own small HDR target, tone mapped into an 8-bit texture) when the frame asks for it.
#include "render/renderer.h"

#include "render/terrain_mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace apex {

struct Renderer::DrawCtx {
  Eigen::Matrix4f view, proj, view_proj, prev_view_proj;
  Eigen::Matrix4f sky_inv, sky_prev_view_proj;  // rotation-only matrices for the sky's directions and velocity
  Eigen::Vector3f eye;
  bool env_pass = false;
  const CarPose* car = nullptr;
  const std::vector<CarPose>* others = nullptr;  // drawn unless env_pass
};

namespace {

Eigen::Matrix4f translate(const Eigen::Vector3f& t) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 1>(0, 3) = t;
  return m;
}

Eigen::Matrix4f rotate(const Eigen::Quaternionf& q) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = q.toRotationMatrix();
  return m;
}

Eigen::Matrix4f rotation_only(const Eigen::Matrix4f& view) {
  Eigen::Matrix4f m = view;
  m.block<3, 1>(0, 3).setZero();
  return m;
}

}  // namespace

Renderer::Renderer(const RenderSettings& settings, const std::string& dir, const MeshData& track,
                   const MeshData& car_body, const MeshData& wheel, const CarModelPlacement& placement)
    : settings_(settings), placement_(placement) {
  mesh_ = Shader(dir, "mesh.vert", "mesh.frag");
  shadow_ = Shader(dir, "shadow.vert", "shadow.frag");
  sky_shader_ = Shader(dir, "fullscreen.vert", "sky.frag");
  bright_ = Shader(dir, "fullscreen.vert", "bright.frag");
  blur_ = Shader(dir, "fullscreen.vert", "blur.frag");
  composite_ = Shader(dir, "fullscreen.vert", "composite.frag");
  track_ = std::make_unique<GpuMesh>(track, textures_);
  body_ = std::make_unique<GpuMesh>(car_body, textures_);
  wheel_ = std::make_unique<GpuMesh>(wheel, textures_);
  glGenVertexArrays(1, &empty_vao_);
}

void Renderer::set_terrain(const Terrain& t) { terrain_ = std::make_unique<GpuTerrain>(t); }

Renderer::~Renderer() {
  if (empty_vao_) glDeleteVertexArrays(1, &empty_vao_);
}

void Renderer::ensure_targets(int w, int h) {
  const int sw = std::max(16, static_cast<int>(w * settings_.render_scale));
  const int sh = std::max(16, static_cast<int>(h * settings_.render_scale));
  if (hdr_.width != sw || hdr_.height != sh) {
    hdr_ = RenderTarget(sw, sh, GL_RGBA16F, true, true);
    bloom_a_ = RenderTarget(std::max(sw / 2, 8), std::max(sh / 2, 8), GL_RGBA16F, false, false);
    bloom_b_ = RenderTarget(bloom_a_.width, bloom_a_.height, GL_RGBA16F, false, false);
  }
  if (settings_.shadows && shadow_map_.size != settings_.shadow_map_size)
    shadow_map_ = ShadowMap(settings_.shadow_map_size);
  if (!shadow_map_.fbo) shadow_map_ = ShadowMap(16);  // a lit stand-in so the sampler is always complete
  const int es = settings_.reflections ? settings_.reflection_size : 16;
  if (env_size_ != es) {
    env_ = EnvCube(es);
    env_size_ = es;
    env_age_ = 1 << 20;
  }
}

std::array<Eigen::Matrix4f, 5> Renderer::car_matrices(const CarPose& c) const {
  std::array<Eigen::Matrix4f, 5> m;
  const CarModelPlacement& placement = c.placement ? *c.placement : placement_;
  m[0] = translate(c.position) * rotate(c.orientation) * translate(placement.body_offset);
  for (int i = 0; i < 4; ++i) {
    const WheelPose& w = c.wheels[i];
    Eigen::Quaternionf q = c.orientation * Eigen::Quaternionf(Eigen::AngleAxisf(w.steer, Eigen::Vector3f::UnitZ()));
    // The model's outer face is +y; a right wheel is turned half round, which reverses its rolling axis.
    if (!w.left) q = q * Eigen::Quaternionf(Eigen::AngleAxisf(3.14159265f, Eigen::Vector3f::UnitZ()));
    q = q * Eigen::Quaternionf(Eigen::AngleAxisf(w.left ? w.spin_angle : -w.spin_angle, Eigen::Vector3f::UnitY()));
    Eigen::Matrix4f s = Eigen::Matrix4f::Identity();
    s.block<3, 3>(0, 0) *= placement.wheel_scale;
    m[1 + i] = translate(w.center) * rotate(q) * s;
  }
  return m;
}

void Renderer::set_sky_uniforms(const Shader& s) const {
  const SkyParams& p = sky_params_;
  Eigen::Vector3f inv_wl;
  for (int k = 0; k < 3; ++k) inv_wl[k] = 1.0f / std::pow(p.wavelength[k], 4.0f);
  const float pi4 = 4.0f * 3.14159265f, scale = 1.0f / (p.outer_radius - p.inner_radius);
  s.set("u_sun_dir", sky_.sun_dir);
  s.set("u_inv_wavelength", inv_wl);
  s.set("u_camera_height", p.camera_height);
  s.set("u_inner_radius", p.inner_radius);
  s.set("u_outer_radius", p.outer_radius);
  s.set("u_kr_esun", p.kr * p.sun_brightness);
  s.set("u_km_esun", p.km * p.sun_brightness);
  s.set("u_kr_4pi", p.kr * pi4);
  s.set("u_km_4pi", p.km * pi4);
  s.set("u_scale", scale);
  s.set("u_scale_depth", p.scale_depth);
  s.set("u_scale_over_scale_depth", scale / p.scale_depth);
  s.set("u_g", p.mie_g);
  s.set("u_samples", settings_.sky_samples);
  s.set("u_scattering", settings_.sky_scattering ? 1 : 0);
  s.set("u_sun_color", sky_.sun_color);
  s.set("u_horizon", sky_.horizon);
  s.set("u_ambient_sky", sky_.ambient_sky);
}

void Renderer::draw_sky(const DrawCtx& ctx) {
  sky_shader_.use();
  set_sky_uniforms(sky_shader_);
  sky_shader_.set("u_inv_view_proj", ctx.sky_inv);
  sky_shader_.set("u_prev_view_proj", ctx.sky_prev_view_proj);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
}

void Renderer::draw_mesh(const GpuMesh& mesh, const Eigen::Matrix4f& model, const Eigen::Matrix4f& prev_model,
                         bool car, const Eigen::Matrix4f* cull) {
  const Shader& s = *active_;
  s.set("u_model", model);
  if (&s == &mesh_) {
    s.set("u_prev_model", prev_model);
    s.set("u_is_car", car ? 1 : 0);
  }
  glBindVertexArray(mesh.vao());
  for (const GpuPart& p : mesh.parts()) {
    // The track is in world coordinates: its chunks out of this pass's view are skipped.
    if (cull && !box_in_view(*cull, p.lo, p.hi)) continue;
    if (cull) ++stats_.track_draws, stats_.track_triangles += p.index_count / 3;
    const GpuMaterial& m = mesh.materials()[p.material];
    s.set("u_alpha_test", m.cutout ? 1 : 0);
    if (m.cutout || &s == &mesh_) {
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, m.albedo);
    }
    if (&s == &mesh_) {
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_2D, m.normal);
      s.set("u_base_color", m.base_color);
      s.set("u_roughness", m.roughness);
      s.set("u_kind", static_cast<int>(m.kind));
      s.set("u_has_normal_map", m.has_normal_map && settings_.normal_mapping ? 1 : 0);
    }
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(p.index_count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<uintptr_t>(p.first_index) * sizeof(uint32_t)));
  }
}

void Renderer::draw_shadow(const FrameView& v) {
  // An orthographic box around the camera's focus point, looking down the sun ray; texel-snapped so the
  // shadow edges do not crawl as the camera moves.
  const float ext = settings_.shadow_extent;
  Eigen::Vector3f focus = v.camera.target;
  Eigen::Vector3f L = sky_.sun_dir;
  if (L.z() < 0.05f) L = Eigen::Vector3f(L.x(), L.y(), 0.05f).normalized();
  const Eigen::Vector3f up = std::abs(L.z()) > 0.99f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ();
  Eigen::Matrix4f view = look_at(focus + L * 300.0f, focus, up);
  const float texel = 2.0f * ext / shadow_map_.size;
  Eigen::Vector4f o = view * Eigen::Vector4f(0, 0, 0, 1);
  view(0, 3) -= std::fmod(o.x(), texel);
  view(1, 3) -= std::fmod(o.y(), texel);
  light_view_proj_ = orthographic(ext, ext, 1.0f, 600.0f) * view;
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_map_.fbo);
  glViewport(0, 0, shadow_map_.size, shadow_map_.size);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
  shadow_.use();
  active_ = &shadow_;
  shadow_.set("u_view_proj", light_view_proj_);
  shadow_.set("u_albedo", 0);
  draw_mesh(*track_, Eigen::Matrix4f::Identity(), Eigen::Matrix4f::Identity(), false, &light_view_proj_);
  if (terrain_) stats_.terrain_triangles += terrain_->draw(shadow_, false, v.camera.eye, light_view_proj_, terrain_lod());
  const auto cm = car_matrices(v.car);
  draw_mesh(*body_, cm[0], cm[0], true);
  for (int i = 0; i < 4; ++i) draw_mesh(*wheel_, cm[1 + i], cm[1 + i], true);
  for (const CarPose& other : v.others) {
    const auto om = car_matrices(other);
    for (int i = 0; i < 5; ++i) draw_mesh(i == 0 ? *body_ : *wheel_, om[i], om[i], true);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::draw_scene(const DrawCtx& ctx, bool with_car) {
  mesh_.use();
  active_ = &mesh_;
  set_sky_uniforms(mesh_);
  mesh_.set("u_view_proj", ctx.view_proj);
  mesh_.set("u_prev_view_proj", ctx.prev_view_proj);
  mesh_.set("u_eye", ctx.eye);
  mesh_.set("u_moon_color", sky_.moon_color);
  mesh_.set("u_light_view_proj", light_view_proj_);
  mesh_.set("u_shadows", settings_.shadows ? 1 : 0);
  mesh_.set("u_env_pass", ctx.env_pass ? 1 : 0);
  mesh_.set("u_reflections", settings_.reflections && !ctx.env_pass ? 1 : 0);
  mesh_.set("u_env_max_lod", std::log2(static_cast<float>(env_size_)));
  mesh_.set("u_albedo", 0);
  mesh_.set("u_normal_map", 1);
  mesh_.set("u_shadow_map", 2);
  mesh_.set("u_env", 3);
  const CarPose& car = *ctx.car;
  const bool lights = settings_.headlights && sky_.night;
  const Eigen::Vector3f fwd = car.orientation * Eigen::Vector3f::UnitX();
  const Eigen::Vector3f lamp = car.position + car.orientation * Eigen::Vector3f(2.1f, 0, 0.0f);
  mesh_.set("u_headlights", lights ? 1 : 0);
  mesh_.set("u_head_pos", lamp);
  mesh_.set("u_head_dir", (fwd - 0.04f * (car.orientation * Eigen::Vector3f::UnitZ())).normalized());
  mesh_.set("u_braking", car.braking ? 1 : 0);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, shadow_map_.depth);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_CUBE_MAP, ctx.env_pass ? 0 : env_.cube);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // the track's verges and the wheel faces are seen from both sides
  draw_mesh(*track_, Eigen::Matrix4f::Identity(), Eigen::Matrix4f::Identity(), false, &ctx.view_proj);
  if (terrain_) stats_.terrain_triangles += terrain_->draw(mesh_, true, ctx.eye, ctx.view_proj, terrain_lod());
  if (with_car) {
    const auto cm = car_matrices(car);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    draw_mesh(*body_, cm[0], prev_car_[0], true);
    for (int i = 0; i < 4; ++i) draw_mesh(*wheel_, cm[1 + i], prev_car_[1 + i], true);
    glDisable(GL_CULL_FACE);
  }
  if (ctx.others && !ctx.env_pass) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    for (size_t k = 0; k < ctx.others->size(); ++k) {
      const CarPose& other = (*ctx.others)[k];
      const auto om = car_matrices(other);
      const auto& pm = k < prev_others_.size() ? prev_others_[k] : om;
      mesh_.set("u_braking", other.braking ? 1 : 0);
      for (int i = 0; i < 5; ++i) draw_mesh(i == 0 ? *body_ : *wheel_, om[i], pm[i], true);
    }
    mesh_.set("u_braking", car.braking ? 1 : 0);
    glDisable(GL_CULL_FACE);
  }
}

void Renderer::draw_ghost(const CarPose& ghost, float alpha) {
  // Over the opaque scene: blended into the colour target, the velocity target and the depth left as the scene
  // wrote them (no motion blur of it, and it hides nothing behind it); back faces culled so only its outer shell
  // shows. The mesh shader's lighting, so it is the car seen through.
  const auto gm = car_matrices(ghost);
  mesh_.set("u_alpha", alpha);
  mesh_.set("u_braking", ghost.braking ? 1 : 0);
  glEnablei(GL_BLEND, 0);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  for (int i = 0; i < 5; ++i) draw_mesh(i == 0 ? *body_ : *wheel_, gm[i], gm[i], true);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisablei(GL_BLEND, 0);
  mesh_.set("u_alpha", 1.0f);
}

void Renderer::draw_environment(const FrameView& v) {
  // Six 90-degree views from just above the car's roof (GL cube-map face orientation), without the car.
  static const Eigen::Vector3f dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const Eigen::Vector3f ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  const Eigen::Vector3f c = v.car.position + Eigen::Vector3f(0, 0, 0.8f);
  const Eigen::Matrix4f proj = perspective(90.0f, 1.0f, 0.5f, 3000.0f);
  for (int f = 0; f < 6; ++f) {
    env_.bind_face(f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    DrawCtx ctx;
    ctx.view = look_at(c, c + dirs[f], ups[f]);
    ctx.proj = proj;
    ctx.view_proj = proj * ctx.view;
    ctx.prev_view_proj = ctx.view_proj;
    ctx.sky_inv = (proj * rotation_only(ctx.view)).inverse();
    ctx.sky_prev_view_proj = proj * rotation_only(ctx.view);
    ctx.eye = c;
    ctx.env_pass = true;
    ctx.car = &v.car;
    draw_sky(ctx);
    if (settings_.reflections) draw_scene(ctx, false);
  }
  glBindTexture(GL_TEXTURE_CUBE_MAP, env_.cube);
  glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
  ++stats_.env_updates;
}

void Renderer::draw_mirror(const FrameView& v, int w, int h) {
  // A 3:1 view from the driver's eye point towards the back, without the car (a clear rear window), drawn with
  // this frame's shadow map and sky, tone mapped like the main view but without bloom or motion blur. The
  // projection's x is negated, so the texture is the mirror image: what is behind on the left shows on the left.
  // That reverses the winding, so front faces are clockwise for this pass.
  const int mw = std::max(48, static_cast<int>(std::lround(w * settings_.mirror_width * settings_.render_scale)));
  const int mh = std::max(16, mw / 3);
  if (mirror_hdr_.width != mw || mirror_hdr_.height != mh) {
    mirror_hdr_ = RenderTarget(mw, mh, GL_RGBA16F, false, true);
    mirror_ldr_ = RenderTarget(mw, mh, GL_RGBA8, false, false);
  }
  const CameraPose cam = mirror_camera(v.car.position, v.car.orientation, settings_.mirror_fov_deg);
  DrawCtx ctx;
  ctx.view = look_at(cam.eye, cam.target, cam.up);
  ctx.proj = perspective(cam.fov_deg, static_cast<float>(mw) / static_cast<float>(mh), 0.1f, 4000.0f);
  ctx.proj.row(0) *= -1.0f;
  ctx.view_proj = ctx.proj * ctx.view;
  ctx.prev_view_proj = ctx.view_proj;  // no velocity: the mirror is not motion blurred
  const Eigen::Matrix4f sky_vp = ctx.proj * rotation_only(ctx.view);
  ctx.sky_inv = sky_vp.inverse();
  ctx.sky_prev_view_proj = sky_vp;
  ctx.eye = cam.eye;
  ctx.car = &v.car;
  ctx.others = &v.others;
  mirror_hdr_.bind();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glFrontFace(GL_CW);
  draw_sky(ctx);
  draw_scene(ctx, false);
  glFrontFace(GL_CCW);
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(empty_vao_);
  mirror_ldr_.bind();
  composite(mirror_hdr_.color, false, false);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
}

void Renderer::render(const FrameView& v, int w, int h) {
  const auto t0 = std::chrono::steady_clock::now();
  stats_.track_draws = 0;
  stats_.track_triangles = 0;
  stats_.terrain_triangles = 0;
  sky_ = sky_state(v.time_of_day, sky_params_);
  ensure_targets(w, h);
  const auto cm = car_matrices(v.car);
  if (!have_prev_) prev_car_ = cm;

  if (settings_.shadows) draw_shadow(v);
  const bool prof = std::getenv("APEX_RENDER_PROFILE") != nullptr;
  auto mark = [&](const char* what) {
    if (!prof) return;
    glFinish();
    static auto t = std::chrono::steady_clock::now();
    const auto n = std::chrono::steady_clock::now();
    std::fprintf(stderr, "%s %.1f ms\n", what, std::chrono::duration<double, std::milli>(n - t).count());
    t = n;
  };
  mark("start");
  if (++env_age_ >= settings_.reflection_interval || !settings_.reflections) {
    // Without reflections the cube still holds the sky (16 px) for the paint's ambient specular.
    if (settings_.reflections || env_age_ > 30) draw_environment(v), env_age_ = 0;
  }

  mark("shadow+env");
  DrawCtx ctx;
  const float aspect = static_cast<float>(hdr_.width) / static_cast<float>(hdr_.height);
  ctx.view = look_at(v.camera.eye, v.camera.target, v.camera.up);
  ctx.proj = perspective(v.camera.fov_deg, aspect, 0.1f, 4000.0f);
  ctx.view_proj = ctx.proj * ctx.view;
  const Eigen::Matrix4f sky_vp = ctx.proj * rotation_only(ctx.view);
  if (!have_prev_) prev_view_proj_ = ctx.view_proj, prev_sky_view_proj_ = sky_vp;
  ctx.prev_view_proj = prev_view_proj_;
  ctx.sky_inv = sky_vp.inverse();
  ctx.sky_prev_view_proj = prev_sky_view_proj_;
  ctx.eye = v.camera.eye;
  ctx.car = &v.car;
  ctx.others = &v.others;

  hdr_.bind();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_sky(ctx);
  draw_scene(ctx, true);
  if (v.ghost) draw_ghost(*v.ghost, v.ghost_alpha);
  mark("scene");
  post(w, h);
  mark("post");
  if (v.mirror && settings_.mirror) {
    draw_mirror(v, w, h);
    mark("mirror");
  }

  prev_view_proj_ = ctx.view_proj;
  prev_sky_view_proj_ = sky_vp;
  prev_car_ = cm;
  prev_others_.clear();
  for (const CarPose& other : v.others) prev_others_.push_back(car_matrices(other));
  have_prev_ = true;
  stats_.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace apex
