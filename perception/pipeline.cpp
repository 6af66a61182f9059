#include "perception/pipeline.h"

#include <tbb/task_arena.h>

#include <stdexcept>

#include "perception/parallel.h"

namespace jointsim::perception {

namespace {

using Clock = std::chrono::steady_clock;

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
    frame = ProcessInArena(cloud_ego, ego_speed_mps, ego_yaw_rate_radps, dt_s, T_world_ego);
  });
  return frame;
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
    if (candidate_[c])
      cluster_fits_[c] =
          FitLShape(non_ground_, points_of(c), clusters_.ClusterSize(static_cast<int>(c)),
                    config_.lshape, lshape_ws_[c]);
  });
  fits_.clear();
  for (size_t c = 0; c < clusters; ++c)
    if (candidate_[c]) fits_.push_back(cluster_fits_[c]);
  times.ms[kStageLShape] = MsSince(t);
  times.ms[kStageClassifier] = prefilter_ms;
}

PerceptionFrame Pipeline::ProcessInArena(const core::PointCloud& cloud_ego, double ego_speed_mps,
                                         double ego_yaw_rate_radps, double dt_s,
                                         const core::Pose2* T_world_ego) {
  const Clock::time_point frame_start = Clock::now();
  Clock::time_point t = frame_start;
  PerceptionFrame frame;
  frame.counts.input_points = static_cast<int>(cloud_ego.size());

  // 0. Weather false returns, on the cloud as it was fired (so the removed indices are the
  //    input's); timed with stage 1, as a pre-filter of the region of interest.
  const core::PointCloud* cloud = &cloud_ego;
  weather_removed_.clear();
  if (config_.weather_filter.enabled &&
      FilterWeather(cloud_ego, config_.weather_filter, weather_ws_, filtered_, weather_removed_) >
          0) {
    cloud = &filtered_;
  }
  frame.counts.weather_filtered_points = static_cast<int>(weather_removed_.size());
  frame.weather_removed = weather_removed_;
  const double weather_ms = MsSince(t);

  // 0b. De-skew into the ego frame at the stamp (a no-op copy is skipped when off).
  if (config_.deskew) {
    DeskewCloud(*cloud, ego_speed_mps, ego_yaw_rate_radps, deskewed_);
    if (config_.deskew_tracks.enabled) {
      DeskewTrackedObjects(tracker_.PredictMoving(ego_speed_mps, ego_yaw_rate_radps, dt_s),
                           config_.deskew_tracks, deskewed_);
    }
    cloud = &deskewed_;
  }
  frame.times.ms[kStageDeskew] = MsSince(t);

  // 1. Region of interest and voxel down-sampling.
  CropRegionOfInterest(*cloud, config_.roi, roi_, point_parts_);
  VoxelDownsample(roi_, config_.voxel, voxel_ws_, voxels_);
  frame.counts.roi_points = static_cast<int>(roi_.size());
  frame.counts.voxel_points = static_cast<int>(voxels_.size());
  frame.times.ms[kStageRoiVoxel] = MsSince(t) + weather_ms;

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
  frame.counts.detections = static_cast<int>(detections_.size());
  frame.times.ms[kStageClassifier] += MsSince(t);

  // 6. Tracking.
  frame.obstacles = tracker_.Update(detections_, ego_speed_mps, ego_yaw_rate_radps, dt_s);
  frame.counts.tracks = static_cast<int>(tracker_.tracks().size());
  frame.counts.confirmed_tracks = static_cast<int>(frame.obstacles.size());
  frame.times.ms[kStageTracking] = MsSince(t);

  frame.times.ms[kStageTotal] =
      std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
  ++frame_index_;
  frame.ground = plane_;
  frame.non_ground_points = non_ground_;
  frame.clusters = &clusters_;
  frame.detections = detections_;
  return frame;
}

}  // namespace jointsim::perception
