// Post-processing: bright pass (half resolution), separable Gaussian bloom, then one composite pass doing
// motion blur along the velocity buffer, bloom, exposure, tone mapping and sRGB encoding. The mirror's view is
// tone mapped by the same composite pass, without bloom or motion blur.
#include <algorithm>

#include "render/renderer.h"

namespace apex {

float Renderer::exposure() const {
  if (!settings_.auto_exposure) return settings_.exposure;
  // Eye adaptation, a crude one: the exposure rises as the light from the sky and sun falls (dusk, night),
  // so the headlit road is readable; daylight (ambient luminance ~0.4 and up) keeps the set exposure.
  auto lum = [](const Eigen::Vector3f& c) { return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z(); };
  const float light = lum(sky_.ambient_sky) + 0.1f * lum(sky_.sun_color);
  return settings_.exposure * std::clamp(0.4f / std::max(light, 1e-4f), 1.0f, 6.0f);
}

void Renderer::post(int w, int h) {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(empty_vao_);
  if (settings_.bloom) {
    bloom_a_.bind();
    bright_.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, hdr_.color);
    bright_.set("u_src", 0);
    bright_.set("u_threshold", settings_.bloom_threshold);
    bright_.set("u_exposure", exposure());
    bright_.set("u_texel", Eigen::Vector2f(1.0f / hdr_.width, 1.0f / hdr_.height));
    glDrawArrays(GL_TRIANGLES, 0, 3);
    blur_.use();
    blur_.set("u_src", 0);
    for (int i = 0; i < settings_.bloom_passes; ++i) {
      // Each pass widens the kernel (spacing i + 1 texels) so a few passes spread light far at half resolution.
      const float spacing = 1.0f + i;
      bloom_b_.bind();
      glBindTexture(GL_TEXTURE_2D, bloom_a_.color);
      blur_.set("u_step", Eigen::Vector2f(spacing / bloom_a_.width, 0));
      glDrawArrays(GL_TRIANGLES, 0, 3);
      bloom_a_.bind();
      glBindTexture(GL_TEXTURE_2D, bloom_b_.color);
      blur_.set("u_step", Eigen::Vector2f(0, spacing / bloom_a_.height));
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
  composite(hdr_.color, settings_.bloom, settings_.motion_blur && have_prev_);
}

// Tone maps `scene` into the bound framebuffer, with the bloom and velocity targets of the main view when asked.
void Renderer::composite(GLuint scene, bool bloom, bool motion_blur) {
  composite_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, scene);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, bloom_a_.color);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, hdr_.velocity);
  composite_.set("u_scene", 0);
  composite_.set("u_bloom", 1);
  composite_.set("u_velocity", 2);
  composite_.set("u_bloom_on", bloom ? 1 : 0);
  composite_.set("u_bloom_strength", settings_.bloom_strength);
  composite_.set("u_motion_blur", motion_blur ? 1 : 0);
  composite_.set("u_blur_strength", settings_.motion_blur_strength);
  composite_.set("u_blur_samples", settings_.motion_blur_samples);
  composite_.set("u_exposure", exposure());
  composite_.set("u_tone_mapper", settings_.tone_mapper == ToneMapper::kAces ? 0 : 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glActiveTexture(GL_TEXTURE0);
}

std::vector<float> Renderer::read_hdr() const {
  std::vector<float> px(static_cast<size_t>(hdr_.width) * hdr_.height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, hdr_.fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, hdr_.width, hdr_.height, GL_RGBA, GL_FLOAT, px.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return px;
}

std::vector<uint8_t> Renderer::read_mirror() const {
  std::vector<uint8_t> px(static_cast<size_t>(mirror_ldr_.width) * mirror_ldr_.height * 4);
  if (px.empty()) return px;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, mirror_ldr_.fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, mirror_ldr_.width, mirror_ldr_.height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return px;
}

}  // namespace apex
