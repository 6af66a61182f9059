// The Renderer's set-up: the context, the shaders and their constant tables, the multisampled
// framebuffer, and the town's and vehicles' meshes uploaded once.

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "sim/render/renderer_impl.h"
#include "sim/render/shaders.h"

namespace jointsim::sim {

using render_detail::MeshRange;
using render_detail::ScopedFpEnvironment;

namespace {

constexpr int kMinSizePx = 16;
constexpr int kMaxSizePx = 4096;

// A vertex array over one buffer of MeshVertex: position at 0, normal at 1.
void UploadMeshes(const std::vector<MeshVertex>& vertices, GLuint vao, GLuint vbo) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(MeshVertex)),
               vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offsetof(MeshVertex, nx)));
}

// Draw order of the town's meshes: what stands up first, then the sidewalks, the roads and the
// ground they cover.
int SurfaceRank(SemanticClass semantic) {
  switch (semantic) {
    case SemanticClass::kSidewalk:
      return 1;
    case SemanticClass::kRoad:
      return 2;
    case SemanticClass::kGround:
      return 3;
    default:
      return 0;
  }
}

}  // namespace

void Renderer::Impl::CompilePrograms() {
  using namespace render_detail;
  mesh_program = LinkProgram(kMeshVertexShader, kMeshFragmentShader, "mesh");
  colour_program = LinkProgram(kColourVertexShader, kColourFragmentShader, "overlay");
  point_program = LinkProgram(kPointVertexShader, kPointFragmentShader, "point");
  const auto m = [&](const char* name) { return glGetUniformLocation(mesh_program.get(), name); };
  mesh = {m("u_view"),  m("u_projection"), m("u_model"),      m("u_colour"),
          m("u_light"), m("u_ambient"),    m("u_fog_colour"), m("u_fog_m")};
  const auto p = [&](const char* name) { return glGetUniformLocation(point_program.get(), name); };
  point = {p("u_view_projection"), p("u_model"),    p("u_eye"),  p("u_towards_eye_m"),
           p("u_point_size"),      p("u_by_label"), p("u_ramp"), p("u_ramp_m"),
           p("u_labels")};
  colour_view_projection = glGetUniformLocation(colour_program.get(), "u_view_projection");
  // The colour tables never change: set them once.
  glUseProgram(point_program.get());
  float ramp[3 * kHeightRampSize];
  for (int i = 0; i < kHeightRampSize; ++i) {
    const double z =
        kHeightRampMinM + (kHeightRampMaxM - kHeightRampMinM) * i / (kHeightRampSize - 1);
    const Rgba c = HeightColour(z);
    ramp[3 * i] = c.r / 255.0f;
    ramp[3 * i + 1] = c.g / 255.0f;
    ramp[3 * i + 2] = c.b / 255.0f;
  }
  glUniform3fv(point.ramp, kHeightRampSize, ramp);
  glUniform2f(point.ramp_m, static_cast<float>(kHeightRampMinM),
              static_cast<float>(kHeightRampMaxM));
  float labels[3 * kLabelPaletteSize];
  for (int i = 0; i < kLabelPaletteSize; ++i) {
    const Rgba c = LabelColour(static_cast<SemanticClass>(i));
    labels[3 * i] = c.r / 255.0f;
    labels[3 * i + 1] = c.g / 255.0f;
    labels[3 * i + 2] = c.b / 255.0f;
  }
  glUniform3fv(point.labels, kLabelPaletteSize, labels);
  CheckGl("compiling the shaders");
}

void Renderer::Impl::CreateFramebuffer(int width, int height, int samples) {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples > max_samples) {
    throw std::runtime_error("OpenGL: render.samples " + std::to_string(samples) +
                             " is more than this driver's maximum " + std::to_string(max_samples));
  }
  framebuffer = render_detail::NewFramebuffer();
  colour_buffer = render_detail::NewRenderbuffer();
  depth_buffer = render_detail::NewRenderbuffer();
  const auto storage = [&](GLuint buffer, GLenum format) {
    glBindRenderbuffer(GL_RENDERBUFFER, buffer);
    if (samples > 1)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  };
  storage(colour_buffer.get(), GL_RGBA8);
  storage(depth_buffer.get(), GL_DEPTH_COMPONENT24);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            colour_buffer.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            depth_buffer.get());
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL: the off-screen framebuffer is incomplete");
  render_detail::CheckGl("creating the framebuffer");
}

void Renderer::Impl::CreateStreams() {
  overlay_vao = render_detail::NewVertexArray();
  overlay_vbo = render_detail::NewBuffer();
  glBindVertexArray(overlay_vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ColourVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ColourVertex),
                        reinterpret_cast<const void*>(offsetof(ColourVertex, colour)));
  // The cloud is uploaded as the lidar wrote it: ego-frame position and label of each record.
  points_vao = render_detail::NewVertexArray();
  points_vbo = render_detail::NewBuffer();
  glBindVertexArray(points_vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, points_vbo.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LidarPoint),
                        reinterpret_cast<const void*>(offsetof(LidarPoint, x_ego)));
  glEnableVertexAttribArray(1);
  glVertexAttribIPointer(1, 1, GL_UNSIGNED_BYTE, sizeof(LidarPoint),
                         reinterpret_cast<const void*>(offsetof(LidarPoint, semantic)));
  render_detail::CheckGl("creating the stream buffers");
}

Renderer::Renderer(const Town& town, const std::vector<VehicleMesh>& prototypes,
                   const RenderConfig& config)
    : config_(config) {
  for (const int size : {config.width_px, config.height_px}) {
    if (size < kMinSizePx || size > kMaxSizePx) {
      throw std::invalid_argument("renderer: image size " + std::to_string(size) +
                                  " px is outside [16, 4096]");
    }
  }
  const ScopedFpEnvironment fp;
  impl_ = std::make_unique<Impl>(config.width_px, config.height_px);
  Impl& d = *impl_;
  d.CompilePrograms();
  d.CreateFramebuffer(config.width_px, config.height_px, config.samples);
  std::vector<MeshVertex> vertices;
  for (const TriangleMesh& mesh : town.meshes) {
    if (mesh.triangles.empty()) continue;
    const auto first = static_cast<GLint>(vertices.size());
    AppendFlatShaded(mesh.vertices, mesh.triangles, &vertices);
    d.town_meshes.push_back(
        {"", mesh.semantic, first, static_cast<GLsizei>(vertices.size()) - first});
  }
  std::stable_sort(d.town_meshes.begin(), d.town_meshes.end(),
                   [](const MeshRange& a, const MeshRange& b) {
                     return SurfaceRank(a.semantic) < SurfaceRank(b.semantic);
                   });
  d.town_vao = render_detail::NewVertexArray();
  d.town_vbo = render_detail::NewBuffer();
  UploadMeshes(vertices, d.town_vao.get(), d.town_vbo.get());
  vertices.clear();
  for (const VehicleMesh& mesh : prototypes) {
    const auto first = static_cast<GLint>(vertices.size());
    AppendFlatShaded(mesh.vertices, mesh.triangles, &vertices);
    d.prototypes.push_back(
        {mesh.name, SemanticClass::kVehicle, first, static_cast<GLsizei>(vertices.size()) - first});
  }
  d.vehicle_vao = render_detail::NewVertexArray();
  d.vehicle_vbo = render_detail::NewBuffer();
  UploadMeshes(vertices, d.vehicle_vao.get(), d.vehicle_vbo.get());
  d.CreateStreams();
  render_detail::CheckGl("uploading the town and the vehicle meshes");
  image_.Resize(config.width_px, config.height_px);
}

Renderer::~Renderer() = default;

}  // namespace jointsim::sim
