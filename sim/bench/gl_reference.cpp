#include "sim/bench/gl_reference.h"
#include "sim/render/scene_player.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

// Buffer objects and occlusion queries are GL 1.5; libOSMesa exports them directly, so their
// prototypes are enough and no GetProcAddress table is needed.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace rg1::bench {

namespace {

OSMesaContext context(void* p) { return static_cast<OSMesaContext>(p); }

void rgba(const glm::dvec3& v, float out[4]) {
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(v[i]);
  out[3] = 1.0f;
}

GLenum depth_func(scene::DepthFunc f) {
  switch (f) {
    case scene::DepthFunc::Never: return GL_NEVER;
    case scene::DepthFunc::Less: return GL_LESS;
    case scene::DepthFunc::Equal: return GL_EQUAL;
    case scene::DepthFunc::LessEqual: return GL_LEQUAL;
    case scene::DepthFunc::Greater: return GL_GREATER;
    case scene::DepthFunc::NotEqual: return GL_NOTEQUAL;
    case scene::DepthFunc::GreaterEqual: return GL_GEQUAL;
    case scene::DepthFunc::Always: return GL_ALWAYS;
  }
  return GL_LEQUAL;
}

// The scene's projection maps depth to [0, w] (D3D, the chip's Z buffer); GL clips z to
// [-w, w] and maps that to [0, 1]. Replacing the z row by 2*z - w makes GL's window depth
// z/w, the very value the chip stores, so both Z buffers resolve the same way.
glm::dmat4 gl_projection(const scene::Scene& s) {
  glm::dmat4 p = scene::projection_matrix(s.camera, s.viewport);
  for (int c = 0; c < 4; ++c) p[c][2] = 2.0 * p[c][2] - p[c][3];
  return p;
}

}  // namespace

GlReference::GlReference(const scene::Scene& s, int lp_threads, const std::string& driver) : s_(s) {
  if (driver != "llvmpipe" && driver != "softpipe")
    throw std::runtime_error("GL driver '" + driver + "': llvmpipe or softpipe");
  setenv("GALLIUM_DRIVER", driver.c_str(), 1);
  setenv("LP_NUM_THREADS", std::to_string(lp_threads).c_str(), 1);
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesaCreateContextExt(OSMESA_RGBA, 16-bit depth) failed");
  const int w = s.viewport.width, h = s.viewport.height;
  color_.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0);
  if (!OSMesaMakeCurrent(context(ctx_), color_.data(), GL_UNSIGNED_BYTE, w, h)) {
    OSMesaDestroyContext(context(ctx_));
    throw std::runtime_error("OSMesaMakeCurrent failed for " + std::to_string(w) + "x" + std::to_string(h));
  }
  GLint depth_bits = 0;
  glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
  if (depth_bits != 16) {
    OSMesaDestroyContext(context(ctx_));
    throw std::runtime_error("OSMesa gave a " + std::to_string(depth_bits) + "-bit depth buffer, not 16");
  }
}

GlReference::~GlReference() {
  if (!ctx_) return;
  for (const GpuMesh& m : meshes_) {
    glDeleteBuffers(1, &m.vbo);
    glDeleteBuffers(1, &m.ibo);
  }
  OSMesaDestroyContext(context(ctx_));
}

std::string GlReference::renderer() const {
  const GLubyte* r = glGetString(GL_RENDERER);
  return r ? reinterpret_cast<const char*>(r) : "?";
}

int GlReference::llvmpipe_threads() {
  int n = 0;
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream comm(task.path() / "comm");
    std::string name;
    if (std::getline(comm, name) && name.rfind("llvmpipe-", 0) == 0) ++n;
  }
  return n;
}

void GlReference::upload() {
  meshes_.clear();
  for (const scene::Mesh& m : s_.meshes) {
    // The chip's vertex layout (position xyz, normal xyz, float32) in one interleaved buffer,
    // 16-bit indices whenever they fit, as the driver uploads them.
    const std::vector<float> v = render::interleave_vertices(m);
    GpuMesh g;
    g.count = static_cast<int>(m.indices.size());
    g.u32 = m.positions.size() > 0xFFFF;
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    if (g.u32) {
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * 4), m.indices.data(), GL_STATIC_DRAW);
    } else {
      std::vector<uint16_t> i16(m.indices.begin(), m.indices.end());
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(i16.size() * 2), i16.data(), GL_STATIC_DRAW);
    }
    meshes_.push_back(g);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

void GlReference::draw_objects(int f) {
  const scene::RenderState& st = s_.state;
  glViewport(0, 0, s_.viewport.width, s_.viewport.height);

  // Depth test off with writes on still writes on the chip; GL skips the write when the test
  // is disabled, so that case becomes "always pass".
  if (st.depth_test || st.depth_write) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(st.depth_test ? depth_func(st.depth_func) : GL_ALWAYS);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  glDepthMask(st.depth_write ? GL_TRUE : GL_FALSE);
  if (st.cull == scene::CullMode::None) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(st.cull == scene::CullMode::Back ? GL_BACK : GL_FRONT);
  }
  glFrontFace(GL_CCW);
  // GL's flat shading takes the last vertex's colour, the chip's the first: flat scenes differ
  // in colour per triangle but not in work.
  glShadeModel(st.shading == scene::Shading::Flat ? GL_FLAT : GL_SMOOTH);
  // The chip normalizes after the normal matrix; the demo's floor is scaled non-uniformly.
  glEnable(GL_NORMALIZE);

  if (s_.fog.mode == scene::FogMode::Off) {
    glDisable(GL_FOG);
  } else {
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, s_.fog.mode == scene::FogMode::Linear ? GL_LINEAR
                        : s_.fog.mode == scene::FogMode::Exp  ? GL_EXP
                                                              : GL_EXP2);
    glFogf(GL_FOG_START, static_cast<float>(s_.fog.start));
    glFogf(GL_FOG_END, static_cast<float>(s_.fog.end));
    glFogf(GL_FOG_DENSITY, static_cast<float>(s_.fog.density));
    float fc[4];
    rgba(s_.fog.color, fc);
    glFogfv(GL_FOG_COLOR, fc);
    glHint(GL_FOG_HINT, s_.fog.per_pixel ? GL_NICEST : GL_FASTEST);
  }

  const glm::dmat4 view = scene::view_matrix(s_.camera);
  glMatrixMode(GL_PROJECTION);
  const glm::dmat4 proj = gl_projection(s_);
  glLoadMatrixd(glm::value_ptr(proj));
  glMatrixMode(GL_MODELVIEW);

  if (st.lighting) {
    glEnable(GL_LIGHTING);
    float amb[4];
    rgba(s_.global_ambient, amb);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, st.local_viewer ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    // Eye-space light vectors computed in double, as the scene player does, and handed over
    // with an identity modelview so GL does not transform them a second time.
    glLoadIdentity();
    const float zero[4] = {0, 0, 0, 1};
    for (int n = 0; n < 8; ++n) {
      const GLenum id = static_cast<GLenum>(GL_LIGHT0 + n);
      if (static_cast<size_t>(n) >= s_.lights.size()) {
        glDisable(id);
        continue;
      }
      const scene::Light& l = s_.lights[static_cast<size_t>(n)];
      glEnable(id);
      float d[4], sp[4];
      rgba(l.diffuse, d);
      rgba(l.specular, sp);
      glLightfv(id, GL_AMBIENT, zero);  // the chip has no per-light ambient
      glLightfv(id, GL_DIFFUSE, d);
      glLightfv(id, GL_SPECULAR, sp);
      const glm::dvec3 dir = glm::dmat3(view) * l.direction;
      if (l.type == scene::LightType::Directional) {
        // GL's directional position points towards the light, the scene's direction away.
        const float pos[4] = {static_cast<float>(-dir.x), static_cast<float>(-dir.y), static_cast<float>(-dir.z), 0.0f};
        glLightfv(id, GL_POSITION, pos);
        glLightf(id, GL_SPOT_CUTOFF, 180.0f);
        glLightf(id, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(id, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(id, GL_QUADRATIC_ATTENUATION, 0.0f);
        continue;
      }
      const glm::dvec3 p = glm::dvec3(view * glm::dvec4(l.position, 1.0));
      const float pos[4] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), 1.0f};
      glLightfv(id, GL_POSITION, pos);
      glLightf(id, GL_CONSTANT_ATTENUATION, static_cast<float>(l.att0));
      glLightf(id, GL_LINEAR_ATTENUATION, static_cast<float>(l.att1));
      glLightf(id, GL_QUADRATIC_ATTENUATION, static_cast<float>(l.att2));
      if (l.type == scene::LightType::Spot) {
        // The chip's spot factor is max(-L.d, 0)^f with no cone edge: a 90 degree cutoff.
        const float sd[3] = {static_cast<float>(dir.x), static_cast<float>(dir.y), static_cast<float>(dir.z)};
        glLightfv(id, GL_SPOT_DIRECTION, sd);
        glLightf(id, GL_SPOT_EXPONENT, std::clamp(static_cast<float>(l.spot_falloff), 0.0f, 128.0f));
        glLightf(id, GL_SPOT_CUTOFF, 90.0f);
      } else {
        glLightf(id, GL_SPOT_CUTOFF, 180.0f);
      }
    }
  } else {
    glDisable(GL_LIGHTING);
  }

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const scene::Object& o : s_.objects) {
    const glm::dmat4 mv = view * scene::model_matrix(o.transform, f);
    glLoadMatrixd(glm::value_ptr(mv));
    const scene::Material& m = o.material;
    if (st.lighting) {
      float e[4], a[4], d[4], sp[4];
      rgba(m.emissive, e);
      rgba(m.ambient, a);
      rgba(m.diffuse, d);
      rgba(m.specular, sp);
      glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e);
      glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
      glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
      glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, sp);
      glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, std::clamp(static_cast<float>(m.shininess), 0.0f, 128.0f));
    } else {
      glColor3f(std::clamp(static_cast<float>(m.diffuse.r), 0.0f, 1.0f),
                std::clamp(static_cast<float>(m.diffuse.g), 0.0f, 1.0f),
                std::clamp(static_cast<float>(m.diffuse.b), 0.0f, 1.0f));
    }
    const GpuMesh& g = meshes_[o.mesh];
    if (g.count == 0) continue;
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glVertexPointer(3, GL_FLOAT, 24, nullptr);
    glNormalPointer(GL_FLOAT, 24, reinterpret_cast<const void*>(uintptr_t{12}));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    glDrawElements(GL_TRIANGLES, g.count, g.u32 ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT, nullptr);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

void GlReference::frame(int f) {
  const glm::dvec3& cc = s_.state.clear_color;
  glClearColor(static_cast<float>(cc.r), static_cast<float>(cc.g), static_cast<float>(cc.b), 1.0f);
  glClearDepth(s_.state.clear_depth);
  glDepthMask(GL_TRUE);  // glClear honours the mask; the chip's clear does not
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_objects(f);
  glFinish();
}

uint64_t GlReference::samples_passed(int f) {
  const glm::dvec3& cc = s_.state.clear_color;
  glClearColor(static_cast<float>(cc.r), static_cast<float>(cc.g), static_cast<float>(cc.b), 1.0f);
  glClearDepth(s_.state.clear_depth);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  GLuint q = 0;
  glGenQueries(1, &q);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  draw_objects(f);
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint n = 0;
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
  glDeleteQueries(1, &q);
  glFinish();
  return n;
}

Image GlReference::image() const {
  // OSMesa keeps row 0 at the bottom (GL's convention); the chip's capture has it at the top.
  Image img(s_.viewport.width, s_.viewport.height);
  const size_t row = static_cast<size_t>(img.width) * 4;
  for (int y = 0; y < img.height; ++y) {
    const uint8_t* src = &color_[static_cast<size_t>(img.height - 1 - y) * row];
    std::copy(src, src + row, img.at(0, y));
  }
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

}  // namespace rg1::bench
