#pragma once
// Private to sim/render: what the Renderer holds on the GPU (renderer_setup.cpp builds it,
// renderer.cpp draws with it).

#include <xmmintrin.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "sim/render/gl_handles.h"
#include "sim/render/renderer.h"

namespace jointsim::sim {
namespace render_detail {

/// llvmpipe may set flush-to-zero while it draws; the simulation's floating-point environment
/// comes back at scope exit whatever it did.
class ScopedFpEnvironment {
 public:
  ScopedFpEnvironment() : csr_(_mm_getcsr()) {}
  ~ScopedFpEnvironment() { _mm_setcsr(csr_); }
  ScopedFpEnvironment(const ScopedFpEnvironment&) = delete;
  ScopedFpEnvironment& operator=(const ScopedFpEnvironment&) = delete;

 private:
  unsigned csr_;
};

struct MeshRange {
  std::string name;  ///< vehicle prototypes: the model name
  SemanticClass semantic = SemanticClass::kNone;
  GLint first = 0;
  GLsizei count = 0;
};

struct MeshUniforms {
  GLint view, projection, model, colour, light, ambient, fog_colour, fog_m;
};
struct PointUniforms {
  GLint view_projection, model, eye, towards_eye_m, point_size, by_label, ramp, ramp_m, labels;
};

}  // namespace render_detail

struct Renderer::Impl {
  render_detail::OsMesaContext context;
  render_detail::GlName mesh_program, colour_program, point_program;
  render_detail::MeshUniforms mesh{};
  render_detail::PointUniforms point{};
  GLint colour_view_projection = -1;
  render_detail::GlName framebuffer, colour_buffer, depth_buffer;
  render_detail::GlName town_vao, town_vbo, vehicle_vao, vehicle_vbo;
  render_detail::GlName overlay_vao, overlay_vbo, points_vao, points_vbo;
  std::vector<render_detail::MeshRange> town_meshes, prototypes;
  size_t overlay_capacity = 0, points_capacity = 0;

  Impl(int width, int height) : context(width, height) {}
  ~Impl() { context.TryMakeCurrent(); }  // the names below are deleted in this context

  const render_detail::MeshRange& Prototype(const VehicleModel& model) const {
    for (const render_detail::MeshRange& p : prototypes) {
      if (p.name == model.name) return p;
    }
    throw std::invalid_argument("renderer: no mesh for vehicle model '" + model.name + "'");
  }
  void CompilePrograms();
  void CreateFramebuffer(int width, int height, int samples);
  void CreateStreams();
};

}  // namespace jointsim::sim
