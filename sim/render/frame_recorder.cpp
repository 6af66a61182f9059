#include "sim/render/frame_recorder.h"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include "sim/lidar/lidar_scene.h"
#include "sim/world.h"

namespace jointsim::sim {
namespace {

// A shell word: single-quoted, with embedded quotes closed, escaped and reopened.
std::string ShellQuote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Frames and videos of these views left by an earlier run would mix with this run's.
void RemoveOldFrames(const std::filesystem::path& dir, const std::vector<RenderView>& views) {
  if (!std::filesystem::is_directory(dir)) return;
  for (const RenderView view : views) {
    const std::regex frame(std::string(RenderViewName(view)) + "_[0-9]{6,}\\.png");
    const std::string video = std::string(RenderViewName(view)) + ".mp4";
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (std::regex_match(name, frame) || name == video) std::filesystem::remove(entry.path());
    }
  }
}

}  // namespace

double VideoFrameRate(double dt_s, int every_ticks) { return 1.0 / (dt_s * every_ticks); }

std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

std::unique_ptr<FrameRecorder> FrameRecorder::ForRun(const World& world,
                                                     core::StageProfiler& profiler, bool force_on,
                                                     const std::filesystem::path& out_dir) {
  RenderConfig config = world.scenario().render;
  if (!config.enabled && !force_on) return nullptr;
  config.enabled = true;
  return std::make_unique<FrameRecorder>(world, profiler, config, out_dir);
}

FrameRecorder::FrameRecorder(const World& world, core::StageProfiler& profiler,
                             const RenderConfig& config, const std::filesystem::path& out_dir)
    : config_(config),
      dt_s_(world.scenario().dt_s),
      dir_(out_dir / "frames"),
      renderer_(world.town(), LoadVehicleMeshes(VehicleModels()), config),
      profiler_(profiler) {
  for (const RenderView view : config_.views)
    view_stages_.push_back(profiler_.AddStage(std::string("render.") + RenderViewName(view)));
  png_stage_ = profiler_.AddStage("render.png");
  RemoveOldFrames(dir_, config_.views);
  std::filesystem::create_directories(dir_);
}

std::filesystem::path FrameRecorder::FramePath(RenderView view, int64_t tick) const {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06lld.png", RenderViewName(view),
                static_cast<long long>(tick));
  return dir_ / name;
}

void FrameRecorder::Record(const World& world, const TickRecord& record, const EgoEvaluation& ego) {
  const int64_t tick = record.tick;
  if (tick < 0 || tick % config_.every_ticks != 0) return;
  FillSceneFrame(world, record, ego, &frame_);
  for (size_t i = 0; i < config_.views.size(); ++i) {
    const Image* image = nullptr;
    {
      core::ScopedStageTimer timer(profiler_, view_stages_[i]);
      image = &renderer_.Draw(config_.views[i], frame_);
    }
    core::ScopedStageTimer timer(profiler_, png_stage_);
    WritePng(FramePath(config_.views[i], tick), *image, &png_);
  }
  ticks_.push_back(tick);
}

bool FrameRecorder::EncodeVideo(RenderView view, const std::string& ffmpeg) const {
  const std::string name = RenderViewName(view);
  const std::filesystem::path video = dir_ / (name + ".mp4");
  const std::filesystem::path partial = dir_ / (name + ".partial.mp4");
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", VideoFrameRate(dt_s_, config_.every_ticks));
  // The PNGs go down a pipe in tick order; x264 needs even sizes for 4:2:0.
  const std::string command =
      ShellQuote(ffmpeg) + " -hide_banner -loglevel error -nostdin -y -f image2pipe -framerate " +
      rate +
      " -c:v png -i - -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -preset veryfast "
      "-crf 23 -pix_fmt yuv420p -f mp4 " +
      ShellQuote(partial.string());
  // A pipe ffmpeg closed early must give an error status here, not kill the run with SIGPIPE.
  const auto previous = std::signal(SIGPIPE, SIG_IGN);
  FILE* pipe = popen(command.c_str(), "w");
  bool written = pipe != nullptr;
  for (size_t k = 0; written && k < ticks_.size(); ++k) {
    const std::string png = ReadBytes(FramePath(view, ticks_[k]));
    written = !png.empty() && std::fwrite(png.data(), 1, png.size(), pipe) == png.size();
  }
  const int status = pipe ? pclose(pipe) : -1;
  std::signal(SIGPIPE, previous);
  std::error_code error;
  if (written && status == 0) {
    std::filesystem::rename(partial, video, error);
    if (!error) return true;
  }
  std::filesystem::remove(partial, error);
  const int code = status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::fprintf(stderr,
               "warning: ffmpeg could not encode %s (exit status %d); the PNG frames are "
               "there\n",
               video.c_str(), code);
  return false;
}

void FrameRecorder::Finish(bool quiet) {
  const std::string ffmpeg = config_.video && !ticks_.empty() ? FindOnPath("ffmpeg") : "";
  std::string views, videos;
  for (const RenderView view : config_.views) {
    const std::string name = RenderViewName(view);
    views += (views.empty() ? "" : ",") + name;
    if (!ffmpeg.empty() && EncodeVideo(view, ffmpeg)) videos += (videos.empty() ? "" : ",") + name;
  }
  if (quiet) return;
  // "{bev,chase}" for two views, "bev" for one.
  const auto set = [](const std::string& names) {
    return names.find(',') == std::string::npos ? names : "{" + names + "}";
  };
  std::printf("frames: %s/%s_NNNNNN.png (%zu ticks)", dir_.c_str(), set(views).c_str(),
              ticks_.size());
  if (!videos.empty()) std::printf(", videos %s/%s.mp4", dir_.c_str(), set(videos).c_str());
  if (config_.video && ffmpeg.empty() && !ticks_.empty()) std::printf(", no ffmpeg for videos");
  std::printf("\n");
}

}  // namespace jointsim::sim
