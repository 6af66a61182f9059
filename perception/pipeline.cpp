#include "perception/pipeline.h"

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

Pipeline::Pipeline(const PipelineConfig& config) : config_(config), tracker_(config.tracker) {}

void Pipeline::Reset() {
  tracker_.Reset();
  frame_index_ = 0;
}

core::Obstacles Pipeline::Process(const core::PointCloud& cloud_ego, double ego_speed_mps,
                                  double ego_yaw_rate_radps, double dt_s) {
  const Clock::time_point frame_start = Clock::now();
  Clock::time_point t = frame_start;
  counts_ = PerceptionCounts{};
  counts_.input_points = static_cast<int>(cloud_ego.size());

  // 1. Region of interest and voxel down-sampling.
  CropRegionOfInterest(cloud_ego, config_.roi, roi_);
  VoxelDownsample(roi_, config_.voxel, voxel_ws_, voxels_);
  counts_.roi_points = static_cast<int>(roi_.size());
  counts_.voxel_points = static_cast<int>(voxels_.size());
  times_.ms[kStageRoiVoxel] = MsSince(t);

  // 2. Ground removal (RANSAC keyed by the frame index).
  plane_ = FitGroundPlane(voxels_, config_.ground, frame_index_, ground_ws_);
  RemoveGround(voxels_, plane_, config_.ground, non_ground_);
  counts_.ground_found = plane_.found;
  counts_.non_ground_points = static_cast<int>(non_ground_.size());
  times_.ms[kStageGround] = MsSince(t);

  // 3. DBSCAN.
  Dbscan(non_ground_, config_.dbscan, dbscan_ws_, clusters_);
  counts_.clusters = clusters_.size();
  times_.ms[kStageClustering] = MsSince(t);

  // 4. L-shape fitting. The classifier's box-free rules run first (timed with the classifier):
  //    they only skip clusters whose box it would reject anyway, such as walls.
  fits_.clear();
  double prefilter_ms = 0.0;
  for (int c = 0; c < clusters_.size(); ++c) {
    const int count = clusters_.ClusterSize(c);
    const int32_t* indices = clusters_.indices.data() + clusters_.offsets[static_cast<size_t>(c)];
    Clock::time_point t_pre = Clock::now();
    const bool candidate = CouldBeVehicle(non_ground_, indices, count, config_.classifier);
    prefilter_ms += MsSince(t_pre);
    if (candidate)
      fits_.push_back(FitLShape(non_ground_, indices, count, config_.lshape, lshape_ws_));
  }
  times_.ms[kStageLShape] = MsSince(t) - prefilter_ms;

  // 5. Rule-based classifier.
  SelectVehicles(fits_, config_.classifier, config_.lshape, detections_);
  counts_.detections = static_cast<int>(detections_.size());
  times_.ms[kStageClassifier] = MsSince(t) + prefilter_ms;

  // 6. Tracking.
  core::Obstacles obstacles = tracker_.Update(detections_, ego_speed_mps, ego_yaw_rate_radps, dt_s);
  counts_.tracks = static_cast<int>(tracker_.tracks().size());
  counts_.confirmed_tracks = static_cast<int>(obstacles.size());
  times_.ms[kStageTracking] = MsSince(t);

  times_.ms[kStageTotal] =
      std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
  ++frame_index_;
  return obstacles;
}

}  // namespace jointsim::perception
