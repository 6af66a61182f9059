#include "sim/render/renderer.h"

#include <xmmintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "sim/render/gl_handles.h"
#include "sim/render/overlay.h"
#include "sim/render/shaders.h"

namespace jointsim::sim {

using render_detail::GlName;

namespace {

constexpr int kMinSizePx = 16;
constexpr int kMaxSizePx = 4096;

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

void SetMatrix(GLint location, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();
  glUniformMatrix4fv(location, 1, GL_FALSE, f.data());
}

void SetColour(GLint location, Rgba c) {
  glUniform3f(location, c.r / 255.0f, c.g / 255.0f, c.b / 255.0f);
}

void SetVector(GLint location, const Eigen::Vector3d& v) {
  glUniform3f(location, static_cast<float>(v.x()), static_cast<float>(v.y()),
              static_cast<float>(v.z()));
}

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

// Grows a streamed buffer when needed and copies `bytes` into it.
void Stream(GLuint vbo, const void* data, size_t bytes, size_t* capacity) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  if (bytes > *capacity) {
    *capacity = bytes + bytes / 2;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(*capacity), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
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

const Eigen::Vector3d kLightTowards = Eigen::Vector3d(0.35, 0.25, 0.9).normalized();

}  // namespace

struct Renderer::Impl {
  render_detail::OsMesaContext context;
  GlName mesh_program, colour_program, point_program;
  MeshUniforms mesh{};
  PointUniforms point{};
  GLint colour_view_projection = -1;
  GlName framebuffer, colour_buffer, depth_buffer;
  GlName town_vao, town_vbo, vehicle_vao, vehicle_vbo;
  GlName overlay_vao, overlay_vbo, points_vao, points_vbo;
  std::vector<MeshRange> town_meshes, prototypes;
  size_t overlay_capacity = 0, points_capacity = 0;

  Impl(int width, int height) : context(width, height) {}
  ~Impl() { context.MakeCurrent(); }  // the names below are deleted in this context

  const MeshRange& Prototype(const VehicleModel& model) const {
    for (const MeshRange& p : prototypes) {
      if (p.name == model.name) return p;
    }
    throw std::invalid_argument("renderer: no mesh for vehicle model '" + model.name + "'");
  }
  void CompilePrograms();
  void CreateFramebuffer(int width, int height, int samples);
  void CreateStreams();
};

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

Camera Renderer::CameraFor(RenderView view, const core::Pose2& T_world_ego) const {
  return view == RenderView::kBev
             ? BevCamera(T_world_ego, config_.bev, config_.width_px, config_.height_px)
             : ChaseCamera(T_world_ego, config_.chase, config_.width_px, config_.height_px);
}

const Image& Renderer::Draw(RenderView view, const SceneFrame& frame) {
  const ScopedFpEnvironment fp;
  impl_->context.MakeCurrent();
  const Camera camera = CameraFor(view, frame.T_world_ego);
  DrawScene(view, camera, frame);
  DrawOverlayAndPoints(view, camera, frame);
  ReadBack();
  if (config_.overlay) DrawOverlays(view, frame);
  return image_;
}

void Renderer::DrawOverlays(RenderView view, const SceneFrame& frame) {
  const int scale = OverlayScale(config_.height_px);
  const std::vector<std::string> lines = StatusLines(frame, view);
  DrawTextPanel(&image_, 6 * scale, 6 * scale, lines, scale);
  if (view == RenderView::kBev) {
    // A lidar run shows its perceived boxes and points even in a frame where they are empty.
    const bool lidar = frame.status.tracks >= 0 || !frame.cloud.empty();
    const std::vector<LegendEntry> legend = BevLegend(config_.points, lidar, lidar);
    DrawLegend(&image_, 6 * scale, config_.height_px - 6 * scale, legend, scale);
    DrawScaleBar(&image_, config_.width_px - 6 * scale, config_.height_px - 6 * scale,
                 config_.bev.metres_per_pixel, scale);
  }
}

void Renderer::DrawScene(RenderView view, const Camera& camera, const SceneFrame& frame) {
  Impl& d = *impl_;
  const bool bev = view == RenderView::kBev;
  glBindFramebuffer(GL_FRAMEBUFFER, d.framebuffer.get());
  glViewport(0, 0, config_.width_px, config_.height_px);
  const Rgba clear = bev ? colours::kBevBackground : colours::kSky;
  glClearColor(clear.r / 255.0f, clear.g / 255.0f, clear.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glUseProgram(d.mesh_program.get());
  SetMatrix(d.mesh.view, camera.view);
  SetMatrix(d.mesh.projection, camera.projection);
  SetVector(d.mesh.light, kLightTowards);
  glUniform1f(d.mesh.ambient, bev ? 0.6f : 0.45f);
  SetColour(d.mesh.fog_colour, colours::kSky);
  // Fog only in the chase view (the bird's-eye eye is 500 m up).
  glUniform2f(d.mesh.fog_m, bev ? 1e6f : 120.0f, bev ? 2e6f : 420.0f);
  // Nearest surfaces first, the ground last: the depth test then rejects what is hidden before
  // llvmpipe shades it (the ground and roads would otherwise be shaded under everything).
  glBindVertexArray(d.vehicle_vao.get());
  for (const FrameVehicle& v : frame.vehicles) {
    if (v.model == nullptr) continue;
    const MeshRange& p = d.Prototype(*v.model);
    // ~3000 triangles a vehicle: those off the image are not sent at all.
    const double radius =
        0.5 * Eigen::Vector3d(v.model->length_m, v.model->width_m, v.model->height_m).norm();
    const Eigen::Vector3d centre(v.T_world_vehicle.x_m, v.T_world_vehicle.y_m,
                                 0.5 * v.model->height_m);
    if (!SphereMayBeVisible(camera, centre, radius)) continue;
    SetMatrix(d.mesh.model, PlanarTransform(v.T_world_vehicle));
    SetColour(d.mesh.colour, bev ? (v.ego ? colours::kEgo : colours::kBevVehicle)
                                 : VehicleColour(v.actor_id, v.ego));
    glDrawArrays(GL_TRIANGLES, p.first, p.count);
  }
  SetMatrix(d.mesh.model, Eigen::Matrix4d::Identity());
  glBindVertexArray(d.town_vao.get());
  for (const MeshRange& m : d.town_meshes) {  // sorted at set-up: the ground last
    SetColour(d.mesh.colour, MeshColour(m.semantic, view));
    glDrawArrays(GL_TRIANGLES, m.first, m.count);
  }
}

void Renderer::DrawOverlayAndPoints(RenderView view, const Camera& camera,
                                    const SceneFrame& frame) {
  Impl& d = *impl_;
  const bool bev = view == RenderView::kBev;
  BuildOverlay(frame, bev ? BevOverlayStyle(config_.bev.metres_per_pixel) : ChaseOverlayStyle(),
               &overlay_);
  // The bird's-eye view paints in order over the map: stop lines, points, boxes and paths. The
  // chase view keeps the depth test so buildings hide what is behind them, with the bands
  // pulled towards the eye over the road and drawn after the points, over them.
  if (bev) glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -2.0f);
  const auto draw_colour = [&](const std::vector<ColourVertex>& vertices) {
    if (vertices.empty()) return;
    glUseProgram(d.colour_program.get());
    SetMatrix(d.colour_view_projection, camera.view_projection());
    glBindVertexArray(d.overlay_vao.get());
    Stream(d.overlay_vbo.get(), vertices.data(), vertices.size() * sizeof(ColourVertex),
           &d.overlay_capacity);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  };
  draw_colour(overlay_.under_points);
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (!frame.cloud.empty()) {
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUseProgram(d.point_program.get());
    SetMatrix(d.point.view_projection, camera.view_projection());
    SetMatrix(d.point.model, PlanarTransform(frame.T_world_ego));
    SetVector(d.point.eye, camera.eye_world);
    glUniform1f(d.point.towards_eye_m, 0.15f);
    glUniform1f(d.point.point_size, static_cast<float>(config_.point_size_px));
    glUniform1i(d.point.by_label, config_.points == PointColouring::kLabel ? 1 : 0);
    glBindVertexArray(d.points_vao.get());
    Stream(d.points_vbo.get(), frame.cloud.data(), frame.cloud.size_bytes(), &d.points_capacity);
    // Hidden by the town where it stands in front, but never hiding the bands drawn next.
    glDepthMask(GL_FALSE);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(frame.cloud.size()));
    glDepthMask(GL_TRUE);
  }
  if (!bev) glEnable(GL_POLYGON_OFFSET_FILL);
  draw_colour(overlay_.over_points);
  glDisable(GL_POLYGON_OFFSET_FILL);
  render_detail::CheckGl("drawing a frame");
}

void Renderer::ReadBack() {
  Impl& d = *impl_;
  // Resolve the samples into OSMesa's buffer (the default framebuffer), then flip its rows.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, d.framebuffer.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, config_.width_px, config_.height_px, 0, 0, config_.width_px,
                    config_.height_px, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glFinish();
  render_detail::CheckGl("reading the frame back");
  const size_t row = static_cast<size_t>(config_.width_px) * 4;
  const unsigned char* pixels = d.context.pixels().data();
  for (int y = 0; y < config_.height_px; ++y) {
    std::memcpy(image_.rgba.data() + static_cast<size_t>(y) * row,
                pixels + static_cast<size_t>(config_.height_px - 1 - y) * row, row);
  }
}

}  // namespace jointsim::sim
