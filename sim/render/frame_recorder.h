#pragma once
// Rendering in the run loop: every `render.every` ticks each view of the tick just stepped is
// drawn and written to <out>/frames/<view>_<tick, 6 digits>.png; after the run the frames of
// each view become <out>/frames/<view>.mp4 when ffmpeg is installed. The time it takes goes to
// the world's profile (timings.json: render.<view>, render.png), never to metrics.json.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/profiler.h"
#include "sim/render/render_config.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_frame.h"

namespace jointsim::sim {

class World;
struct TickRecord;     // sim/tick_record.h
struct EgoEvaluation;  // sim/metrics/ego_evaluation.h

class FrameRecorder {
 public:
  /// The recorder of a run when rendering is on (the scenario's `render:` block, or
  /// force_on from --render), else nullptr. Builds the renderer (throws std::runtime_error when
  /// OSMesa fails) and then clears this run's views' old frames from <out_dir>/frames.
  /// The render stages' times go to `profiler` (the run's, beside the tick's stages).
  static std::unique_ptr<FrameRecorder> ForRun(const World& world, core::StageProfiler& profiler,
                                               bool force_on, const std::filesystem::path& out_dir);

  FrameRecorder(const World& world, core::StageProfiler& profiler, const RenderConfig& config,
                const std::filesystem::path& out_dir);
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  /// After World::Step: draws and writes the frames when the tick just stepped is selected.
  void Record(const World& world, const TickRecord& record, const EgoEvaluation& ego);
  /// Encodes <view>.mp4 from the frames written (when config.video and ffmpeg is on the PATH).
  /// A failure is a warning on stderr, not an error. Prints where the frames are unless quiet.
  void Finish(bool quiet);

  const std::vector<int64_t>& frame_ticks() const { return ticks_; }
  std::filesystem::path FramePath(RenderView view, int64_t tick) const;

 private:
  /// Pipes this view's frames through ffmpeg; false (after a warning) when it failed.
  bool EncodeVideo(RenderView view, const std::string& ffmpeg) const;

  RenderConfig config_;
  double dt_s_;
  std::filesystem::path dir_;
  Renderer renderer_;
  core::StageProfiler& profiler_;
  std::vector<int> view_stages_;
  int png_stage_ = -1;
  SceneFrame frame_;
  std::string png_;
  std::vector<int64_t> ticks_;
};

/// The frame rate of a run's video: one frame every `every_ticks` ticks of dt_s.
double VideoFrameRate(double dt_s, int every_ticks);

/// An executable's path found on $PATH, or "" when there is none.
std::string FindOnPath(const std::string& name);

}  // namespace jointsim::sim
