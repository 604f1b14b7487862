#include "sim/render/scene_player.h"

#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace rg1::render {

using namespace rg1::regs;

namespace {

uint8_t to_u8(double c) {
  if (!(c > 0.0)) return 0;
  if (c >= 1.0) return 255;
  return static_cast<uint8_t>(std::lround(c * 255.0));
}

void rgb(const glm::dvec3& v, float out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(v[i]);
}

driver::Material material(const scene::Material& m) {
  driver::Material d;
  rgb(m.emissive, d.emissive);
  rgb(m.ambient, d.ambient);
  rgb(m.diffuse, d.diffuse);
  rgb(m.specular, d.specular);
  d.shininess = static_cast<float>(m.shininess);
  return d;
}

driver::Light eye_light(const scene::Light& l, const glm::dmat4& view) {
  driver::Light d;
  switch (l.type) {
    case scene::LightType::Directional: d.type = light_ctrl::Type::DIRECTIONAL; break;
    case scene::LightType::Point: d.type = light_ctrl::Type::POINT; break;
    case scene::LightType::Spot: d.type = light_ctrl::Type::SPOT; break;
  }
  rgb(glm::dvec3(view * glm::dvec4(l.position, 1.0)), d.position);
  rgb(glm::dmat3(view) * l.direction, d.direction);
  rgb(l.diffuse, d.diffuse);
  rgb(l.specular, d.specular);
  d.atten[0] = static_cast<float>(l.att0);
  d.atten[1] = static_cast<float>(l.att1);
  d.atten[2] = static_cast<float>(l.att2);
  d.range = static_cast<float>(l.range);
  d.falloff = static_cast<float>(l.spot_falloff);
  return d;
}

}  // namespace

driver::FramebufferConfig framebuffer_config(const scene::Scene& s) {
  driver::FramebufferConfig fb;
  fb.width = s.viewport.width;
  fb.height = s.viewport.height;
  fb.color = s.state.color_format == scene::ColorFormat::RGB565 ? fb_format::Color::RGB565 : fb_format::Color::RGBA8888;
  switch (s.state.depth_format) {
    case scene::DepthFormat::Z16: fb.depth = fb_format::Depth::Z16; break;
    case scene::DepthFormat::Z24: fb.depth = fb_format::Depth::Z24; break;
    case scene::DepthFormat::Z32F: fb.depth = fb_format::Depth::Z32F; break;
  }
  switch (s.state.aa) {
    case scene::AAMode::None: fb.aa = fb_format::Aa::NONE; break;
    case scene::AAMode::Grid2x2: fb.aa = fb_format::Aa::GRID2X2; break;
    case scene::AAMode::Grid4x4: fb.aa = fb_format::Aa::GRID4X4; break;
    case scene::AAMode::Rotated4: fb.aa = fb_format::Aa::ROTATED4; break;
    case scene::AAMode::Random: fb.aa = fb_format::Aa::RANDOM; break;
    case scene::AAMode::Quincunx: fb.aa = fb_format::Aa::QUINCUNX; break;
  }
  fb.dither = s.state.dither;
  fb.buffers = s.state.buffers;
  for (const glm::ivec2& j : s.state.jitter)
    fb.jitter.emplace_back(static_cast<uint8_t>(j.x), static_cast<uint8_t>(j.y));
  return fb;
}

uint32_t clear_depth_value(const scene::Scene& s) {
  const double d = s.state.clear_depth;
  const double scale = s.state.depth_format == scene::DepthFormat::Z16 ? 65535.0 : 16777215.0;
  if (!(d > 0.0)) return 0;
  if (d >= 1.0) return static_cast<uint32_t>(scale);
  return static_cast<uint32_t>(std::lround(d * scale));
}

ScenePlayer::ScenePlayer(const scene::Scene& s, driver::Device& dev) : s_(s), dev_(dev) {
  // A scene that opted in to NaN and Inf (a stability test) gets them to the chip.
  if (s.allow_nonfinite) dev_.set_allow_nonfinite(true);
}

std::vector<float> interleave_vertices(const scene::Mesh& m) {
  std::vector<float> v;
  v.reserve(m.positions.size() * 6);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) v.push_back(static_cast<float>(m.positions[i][k]));
    for (int k = 0; k < 3; ++k) v.push_back(static_cast<float>(i < m.normals.size() ? m.normals[i][k] : 0.0));
  }
  return v;
}

void ScenePlayer::upload() {
  dev_.configure(framebuffer_config(s_));
  meshes_.assign(s_.meshes.size(), std::nullopt);
  // A mesh no object draws is dead work: uploading it would cost host-bus and memory time and
  // board memory, and change nothing on screen (ScenePlayer.UnusedMeshCostsNothing).
  std::vector<bool> drawn(s_.meshes.size(), false);
  for (const scene::Object& o : s_.objects) drawn[o.mesh] = true;
  for (size_t i = 0; i < s_.meshes.size(); ++i) {
    if (!drawn[i]) continue;
    const scene::Mesh& m = s_.meshes[i];
    try {
      meshes_[i] = dev_.upload_mesh(interleave_vertices(m), m.indices);
    } catch (const driver::OutOfMemory& e) {
      // The loader's limits (triangles, OBJ elements) keep every other refusal of upload_mesh
      // (a CMD_DRAW's 24-bit COUNT) out of reach: memory is the one a loaded scene can meet.
      throw MeshOutOfMemory(e, m);
    }
  }
}

void ScenePlayer::frame(int f) {
  const scene::RenderState& st = s_.state;
  driver::RasterState r;
  r.cull = st.cull == scene::CullMode::None ? render_ctrl::Cull::NONE
           : st.cull == scene::CullMode::Back ? render_ctrl::Cull::BACK : render_ctrl::Cull::FRONT;
  r.flat = st.shading == scene::Shading::Flat;
  r.depth_test = st.depth_test;
  r.depth_write = st.depth_write;
  r.depth_func = static_cast<render_ctrl::DepthFunc>(static_cast<uint32_t>(st.depth_func));
  dev_.set_raster(r);
  dev_.set_tnl({st.lighting, st.specular_needs_ndotl, st.local_viewer});

  driver::FogState fog;
  switch (s_.fog.mode) {
    case scene::FogMode::Off: fog.mode = fog_ctrl::Mode::OFF; break;
    case scene::FogMode::Linear: fog.mode = fog_ctrl::Mode::LINEAR; break;
    case scene::FogMode::Exp: fog.mode = fog_ctrl::Mode::EXP; break;
    case scene::FogMode::Exp2: fog.mode = fog_ctrl::Mode::EXP2; break;
  }
  fog.per_pixel = s_.fog.per_pixel;
  fog.radial = s_.fog.radial;
  fog.start = static_cast<float>(s_.fog.start);
  fog.end = static_cast<float>(s_.fog.end);
  fog.density = static_cast<float>(s_.fog.density);
  for (int k = 0; k < 3; ++k) fog.rgb[k] = to_u8(s_.fog.color[k]);
  dev_.set_fog(fog);

  const glm::dmat4 view = scene::view_matrix(s_.camera);
  const glm::dmat4 proj = scene::projection_matrix(s_.camera, s_.viewport);
  float amb[3];
  rgb(s_.global_ambient, amb);
  dev_.set_global_ambient(amb);
  std::vector<driver::Light> lights;
  for (const scene::Light& l : s_.lights) lights.push_back(eye_light(l, view));
  dev_.set_lights(lights);

  const glm::dvec3& cc = st.clear_color;
  dev_.clear(true, true, uint32_t{to_u8(cc.r)} | uint32_t{to_u8(cc.g)} << 8 | uint32_t{to_u8(cc.b)} << 16 | 0xFF000000u,
             clear_depth_value(s_));

  float p[16];
  driver::to_row_major(glm::value_ptr(proj), 4, p);
  for (const scene::Object& o : s_.objects) {
    const glm::dmat4 mv = view * scene::model_matrix(o.transform, f);
    const glm::dmat3 nm = glm::inverseTranspose(glm::dmat3(mv));
    float m[16], n[9];
    driver::to_row_major(glm::value_ptr(mv), 4, m);
    driver::to_row_major(glm::value_ptr(nm), 3, n);
    dev_.set_matrices(m, p, n);
    dev_.set_material(material(o.material));
    dev_.draw(*meshes_[o.mesh]);
  }
  dev_.swap(st.swap_interval);
}

}  // namespace rg1::render
