// The Renderer's frames: the town and vehicles shaded, the overlays and the cloud, the
// resolve and read-back, the text drawn into the image.

#include "sim/render/renderer.h"

#include <cstddef>
#include <cstring>
#include <string>

#include "sim/render/overlay.h"
#include "sim/render/renderer_impl.h"

namespace jointsim::sim {

using render_detail::MeshRange;
using render_detail::ScopedFpEnvironment;

namespace {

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

// Grows a streamed buffer when needed and copies `bytes` into it.
void Stream(GLuint vbo, const void* data, size_t bytes, size_t* capacity) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  if (bytes > *capacity) {
    *capacity = bytes + bytes / 2;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(*capacity), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
}

const Eigen::Vector3d kLightTowards = Eigen::Vector3d(0.35, 0.25, 0.9).normalized();

}  // namespace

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
    const bool planner = !frame.path_ego.empty() || !frame.planner_obstacles.empty();
    const std::vector<LegendEntry> legend = BevLegend(config_.points, lidar, lidar, planner);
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
