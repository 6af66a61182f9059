#include "perception/pipeline.h"

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <optional>
#include <span>
#include <stdexcept>

#include "perception/parallel.h"

namespace jointsim::perception {

namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kPieceSize = 4096;  ///< points per piece of the fused pass (never the threads)

double MsSince(Clock::time_point& start) {
  const Clock::time_point now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - start).count();
  start = now;
  return ms;
}

}  // namespace

struct Pipeline::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

Pipeline::Pipeline(const PipelineConfig& config, int threads)
    : config_(config), threads_(threads), tracker_(config.tracker) {
  if (threads < 1) throw std::invalid_argument("Pipeline: threads must be >= 1");
  arena_ = std::make_unique<Arena>(threads);
}

Pipeline::~Pipeline() = default;

void Pipeline::Reset() {
  tracker_.Reset();
  frame_index_ = 0;
}

PerceptionFrame Pipeline::Process(const core::PointCloud& cloud_ego, double ego_speed_mps,
                                  double ego_yaw_rate_radps, double dt_s,
                                  const core::Pose2* T_world_ego) {
  PerceptionFrame frame;
  arena_->arena.execute([&] {
    FilterWeather(cloud_ego);
    frame = ProcessFiltered(ego_speed_mps, ego_yaw_rate_radps, dt_s, T_world_ego);
  });
  return frame;
}

// 0. Weather false returns, on the cloud as it was fired (so the removed indices are the
//    input's); timed with stage 1, as a pre-filter of the region of interest.
void Pipeline::FilterWeather(const core::PointCloud& cloud_ego) {
  Clock::time_point t = Clock::now();
  input_points_ = static_cast<int>(cloud_ego.size());
  weathered_ = &cloud_ego;
  weather_removed_.clear();
  if (config_.weather_filter.enabled &&
      perception::FilterWeather(cloud_ego, config_.weather_filter, weather_ws_, filtered_,
                                weather_removed_) > 0) {
    weathered_ = &filtered_;
  }
  weather_ms_ = MsSince(t);
}

// Box fitting of every cluster: the classifier's box-free rules first (timed with the
// classifier: they only skip clusters whose box it would reject anyway, such as walls), then
// the L-shape fit of the candidates; both in parallel over the clusters, each with its own
// workspace, collected in cluster order.
void Pipeline::FitBoxes(PerceptionTimes& times) {
  Clock::time_point t = Clock::now();
  const auto clusters = static_cast<size_t>(clusters_.size());
  candidate_.assign(clusters, 0);
  if (lshape_ws_.size() < clusters) lshape_ws_.resize(clusters);
  cluster_fits_.resize(clusters);
  const auto points_of = [this](size_t c) {
    return clusters_.indices.data() + clusters_.offsets[c];
  };
  ForEachChunk(clusters, 1, [&](size_t c, size_t, size_t) {
    candidate_[c] = CouldBeVehicle(non_ground_, points_of(c),
                                   clusters_.ClusterSize(static_cast<int>(c)), config_.classifier)
                        ? 1
                        : 0;
  });
  const double prefilter_ms = MsSince(t);
  ForEachChunk(clusters, 1, [&](size_t c, size_t, size_t) {
    if (candidate_[c]) {
      cluster_fits_[c] =
          FitLShape(non_ground_, points_of(c), clusters_.ClusterSize(static_cast<int>(c)),
                    config_.lshape, lshape_ws_[c]);
      cluster_fits_[c].cluster = static_cast<int>(c);
    }
  });
  fits_.clear();
  for (size_t c = 0; c < clusters; ++c)
    if (candidate_[c]) fits_.push_back(cluster_fits_[c]);
  times.ms[kStageLShape] = MsSince(t);
  times.ms[kStageClassifier] = prefilter_ms;
}

PerceptionFrame Pipeline::ProcessFiltered(double ego_speed_mps, double ego_yaw_rate_radps,
                                          double dt_s, const core::Pose2* T_world_ego) {
  if (!weathered_) throw std::logic_error("Pipeline::ProcessFiltered before FilterWeather");
  const Clock::time_point frame_start = Clock::now();
  Clock::time_point t = frame_start;
  PerceptionFrame frame;
  frame.counts.input_points = input_points_;
  frame.counts.weather_filtered_points = static_cast<int>(weather_removed_.size());
  frame.weather_removed = weather_removed_;
  const double weather_ms = weather_ms_;
  const core::PointCloud* cloud = weathered_;
  weathered_ = nullptr;

  // 0b + 1. De-skew into the ego frame at the stamp (skipped when off), the region of interest
  //    and the voxel filter, fused over fixed pieces of the cloud (tbb::parallel_pipeline): a
  //    piece is de-skewed, cropped and keyed on any thread, and the voxel sums take the pieces
  //    one after another in input order (serial_in_order), so the serial sums run beside the
  //    parallel work, and every point gets the bits the stages one after another give it (the
  //    same on any thread count). De-skew's time is its CPU time summed over the pieces; the
  //    rest of the pass, with the weather filter, is roi_voxel's.
  const core::PointCloud& in = *cloud;
  const size_t n = in.size();
  std::optional<TrackDeskew> track_deskew;
  if (config_.deskew && config_.deskew_tracks.enabled) {
    track_deskew.emplace(tracker_.PredictMoving(ego_speed_mps, ego_yaw_rate_radps, dt_s,
                                                config_.deskew_tracks.min_speed_mps),
                         config_.deskew_tracks, OldestAge(in));
  }
  if (config_.deskew) deskewed_.resize(n);
  const size_t pieces = (n + kPieceSize - 1) / kPieceSize;
  if (pieces_.size() < pieces) pieces_.resize(pieces);
  size_t roi_points = 0;
  VoxelBegin(n, voxel_ws_);
  std::atomic<int64_t> deskew_ns{0};
  size_t next = 0;
  tbb::parallel_pipeline(
      static_cast<size_t>(2 * threads_),
      tbb::make_filter<void, size_t>(tbb::filter_mode::serial_in_order,
                                     [&](tbb::flow_control& control) -> size_t {
                                       if (next == pieces) control.stop();
                                       return next++;
                                     }) &
          tbb::make_filter<size_t, size_t>(
              tbb::filter_mode::parallel,
              [&](size_t k) {
                const size_t begin = k * kPieceSize,
                             count = std::min(n, begin + kPieceSize) - begin;
                std::span<const core::CloudPoint> points = std::span(in).subspan(begin, count);
                if (config_.deskew) {
                  const Clock::time_point start = Clock::now();
                  const std::span<core::CloudPoint> out(deskewed_.data() + begin, count);
                  DeskewPoints(points, ego_speed_mps, ego_yaw_rate_radps, out.data(),
                               config_.tracker.ego_lever_arm_m);
                  if (track_deskew) track_deskew->Apply(out);
                  points = out;
                  deskew_ns +=
                      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start)
                          .count();
                }
                Piece& piece = pieces_[k];
                piece.points.clear();
                CropRegionOfInterest(points, config_.roi, piece.points);
                piece.keys.resize(piece.points.size());
                piece.homes.resize(piece.points.size());
                VoxelKeys(piece.points, config_.voxel, voxel_ws_, piece.keys.data(),
                          piece.homes.data());
                return k;
              }) &
          tbb::make_filter<size_t, void>(tbb::filter_mode::serial_in_order, [&](size_t k) {
            const Piece& piece = pieces_[k];
            roi_points += piece.points.size();
            VoxelAdd(piece.points, piece.keys.data(), piece.homes.data(), voxel_ws_);
          }));
  VoxelFinish(voxel_ws_, voxels_);
  frame.counts.roi_points = static_cast<int>(roi_points);
  frame.counts.voxel_points = static_cast<int>(voxels_.size());
  frame.times.ms[kStageDeskew] = 1e-6 * static_cast<double>(deskew_ns.load());
  frame.times.ms[kStageRoiVoxel] =
      std::max(0.0, MsSince(t) - frame.times.ms[kStageDeskew]) + weather_ms;

  // 2. Ground removal (RANSAC keyed by the frame index).
  plane_ = FitGroundPlane(voxels_, config_.ground, frame_index_, ground_ws_);
  RemoveGround(voxels_, plane_, config_.ground, non_ground_, point_parts_);
  frame.counts.ground_found = plane_.found;
  frame.counts.non_ground_points = static_cast<int>(non_ground_.size());
  frame.times.ms[kStageGround] = MsSince(t);

  // 3. DBSCAN, then stacked clusters joined.
  Dbscan(non_ground_, config_.dbscan, dbscan_ws_, clusters_);
  MergeStackedClusters(non_ground_, config_.cluster_merge, merge_ws_, clusters_);
  frame.counts.clusters = clusters_.size();
  frame.times.ms[kStageClustering] = MsSince(t);

  // 4. L-shape fitting (with the classifier's box-free rules).
  FitBoxes(frame.times);
  t = Clock::now();

  // 5. Rule-based classifier.
  SelectVehicles(fits_, config_.classifier, config_.lshape, detections_, non_ground_);
  // 5b. Detections off the road, by the map.
  if (config_.map_filter.enabled && area_ && T_world_ego)
    frame.counts.map_filtered = FilterByMap(*area_, *T_world_ego, detections_);
  // 5c. The ends of each detection's silhouette that something nearer hides.
  if (config_.silhouette.enabled) {
    azimuth_index_.Build(non_ground_, config_.lshape.sensor_xy_ego);
    ForEachChunk(detections_.size(), 1, [&](size_t d, size_t, size_t) {
      const SilhouetteCuts cuts =
          FindCuts(detections_[d], non_ground_, clusters_.labels, azimuth_index_,
                   config_.lshape.sensor_xy_ego, config_.classifier.sensor_z_m, config_.silhouette);
      detections_[d].cut_right = cuts.right;
      detections_[d].cut_left = cuts.left;
    });
  }
  frame.counts.detections = static_cast<int>(detections_.size());
  frame.times.ms[kStageClassifier] += MsSince(t);

  // 6. Tracking, with each detection's outline for the speed measurement (in parallel over the
  //    detections).
  const bool registration = config_.tracker.registration.enabled;
  outlines_.resize(registration ? detections_.size() : 0);
  if (outline_ws_.size() < outlines_.size()) outline_ws_.resize(outlines_.size());
  ForEachChunk(outlines_.size(), 1, [&](size_t d, size_t, size_t) {
    const int c = detections_[d].cluster;
    if (c < 0 || detections_[d].occluded) {  // the tracker takes no outline seen over a vehicle
      outlines_[d].clear();
      return;
    }
    ExtractOutline(non_ground_,
                   clusters_.indices.data() + clusters_.offsets[static_cast<size_t>(c)],
                   clusters_.ClusterSize(c), plane_, config_.tracker.registration, outline_ws_[d],
                   outlines_[d]);
  });
  frame.obstacles =
      tracker_.Update(detections_, ego_speed_mps, ego_yaw_rate_radps, dt_s, outlines_);
  frame.counts.tracks = static_cast<int>(tracker_.tracks().size());
  frame.counts.confirmed_tracks = static_cast<int>(frame.obstacles.size());
  frame.times.ms[kStageTracking] = MsSince(t);

  frame.times.ms[kStageTotal] =
      std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count() + weather_ms;
  ++frame_index_;
  frame.ground = plane_;
  frame.non_ground_points = non_ground_;
  frame.clusters = &clusters_;
  frame.detections = detections_;
  return frame;
}

}  // namespace jointsim::perception
