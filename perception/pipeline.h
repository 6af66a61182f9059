#pragma once
// The perception pipeline of the paper's "Lidar perception" section: per tick, de-skew (ours: the
// paper's CARLA lidar has no spin), region of interest and voxel filter, RANSAC ground removal,
// DBSCAN, L-shape fitting, the rule-based classifier and UKF-GNN tracking, each stage timed. Input
// is the ego-frame cloud (no labels) and the ego's speed and yaw rate (the paper's tachometer and
// IMU); output is the planner's obstacle message, exactly as ground truth would provide it.

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "core/obstacle.h"
#include "core/point_cloud.h"
#include "perception/classifier.h"
#include "perception/cluster_merge.h"
#include "perception/dbscan.h"
#include "perception/deskew.h"
#include "perception/ground.h"
#include "perception/lshape.h"
#include "perception/map_filter.h"
#include "perception/preprocess.h"
#include "perception/registration.h"
#include "perception/silhouette.h"
#include "perception/tracker.h"
#include "perception/weather_filter.h"

namespace jointsim::perception {

struct PipelineConfig {
  WeatherFilterConfig weather_filter;
  /// Stage 0: move every point into the ego frame at the revolution's end with the ego's
  /// odometry (deskew.h). Without it a spinning lidar's static world is sheared by the ego's
  /// motion during the sweep; with it only moving vehicles stay skewed.
  bool deskew = true;
  ObjectDeskewConfig deskew_tracks;  ///< then moving tracks' points by their velocity (deskew.h)
  RoiConfig roi;
  VoxelConfig voxel;
  GroundConfig ground;
  DbscanConfig dbscan;
  ClusterMergeConfig cluster_merge;  ///< then stacked clusters joined (a car split at its windows)
  LShapeConfig lshape;
  ClassifierConfig classifier;
  MapFilterConfig map_filter;   ///< then detections off the road dropped (with a map and a pose)
  SilhouetteConfig silhouette;  ///< then the ends of each detection hidden by something nearer
  TrackerConfig tracker;
};

enum PerceptionStage : int {
  kStageDeskew = 0,
  kStageRoiVoxel,
  kStageGround,
  kStageClustering,
  kStageLShape,
  kStageClassifier,
  kStageTracking,
  kStageTotal,
  kStageCount,
};

inline constexpr std::array<std::string_view, kStageCount> kPerceptionStageNames = {
    "deskew", "roi_voxel", "ground", "clustering", "lshape", "classifier", "tracking", "total"};

/// Wall-clock time of each stage of the last frame, in ms (never reaches deterministic output).
/// De-skew, the region of interest and the voxel filter run as one pass over pieces of the cloud
/// (pipeline.cpp): "deskew" is the de-skew's time summed over the pieces (on several threads,
/// CPU time), "roi_voxel" the rest of that pass's wall time and the weather filter's.
struct PerceptionTimes {
  std::array<double, kStageCount> ms{};
};

/// Sizes at each stage of the last frame (deterministic).
struct PerceptionCounts {
  int input_points = 0;
  int weather_filtered_points = 0;  ///< removed by the weather filter (stage 0)
  int roi_points = 0;
  int voxel_points = 0;
  int non_ground_points = 0;
  int clusters = 0;
  int detections = 0;
  int map_filtered = 0;  ///< detections the map filter dropped (stage 5b)
  int tracks = 0;
  int confirmed_tracks = 0;
  bool ground_found = false;
};

/// One frame's result: the obstacles and everything found on the way to them. The spans and the
/// clusters view the pipeline's buffers, so they are valid until the next Process.
struct PerceptionFrame {
  core::Obstacles obstacles;  ///< the confirmed tracks in the current ego frame
  PerceptionCounts counts;    ///< sizes at each stage (deterministic)
  PerceptionTimes times;      ///< wall time of each stage (never reaches deterministic output)
  GroundPlane ground;
  std::span<const Eigen::Vector3f> non_ground_points;
  const Clusters* clusters = nullptr;        ///< DBSCAN's clusters over non_ground_points
  std::span<const int32_t> weather_removed;  ///< input indices the weather filter removed
  std::span<const BoxFit> detections;        ///< boxes the classifier kept, before tracking
};

class Pipeline {
 public:
  /// threads: the pipeline's TBB arena (its stages run their loops in parallel there); the
  /// output never depends on it. Throws std::invalid_argument for threads < 1.
  explicit Pipeline(const PipelineConfig& config = {}, int threads = 1);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  /// One lidar frame: the cloud in the ego frame (each point in the frame of its firing time,
  /// CloudPoint::age_s before the stamp), the ego's speed and yaw rate now, and the time since
  /// the previous frame. With a drivable area set and map_filter enabled, `T_world_ego` (the
  /// ego's localised pose in the map's frame at the stamp) lets the map filter drop detections
  /// off the road; without a pose the filter is skipped.
  PerceptionFrame Process(const core::PointCloud& cloud_ego, double ego_speed_mps,
                          double ego_yaw_rate_radps, double dt_s,
                          const core::Pose2* T_world_ego = nullptr);

  /// Process in two halves, for a caller that runs a frame's processing beside other work
  /// (sim::LidarSensing overlaps it with the next revolution's ray cast): FilterWeather on the
  /// cloud as fired, after which weather_removed() is this frame's, then ProcessFiltered, the
  /// rest of Process on that cloud, which must stay alive and unchanged until it returns.
  /// Process is exactly the two one after the other, in the pipeline's arena; these two run
  /// their parallel loops in the calling thread's arena (call them from inside a
  /// tbb::task_arena of your own).
  void FilterWeather(const core::PointCloud& cloud_ego);
  PerceptionFrame ProcessFiltered(double ego_speed_mps, double ego_yaw_rate_radps, double dt_s,
                                  const core::Pose2* T_world_ego = nullptr);

  /// The map's drivable area for the map filter (shared, read only; null: none).
  void SetDrivableArea(std::shared_ptr<const DrivableArea> area) { area_ = std::move(area); }

  /// The tracks remembered across frames.
  const Tracker& tracker() const { return tracker_; }
  uint64_t frame_index() const { return frame_index_; }
  int threads() const { return threads_; }
  /// The input indices the weather filter removed in the last frame (valid until the next).
  std::span<const int32_t> weather_removed() const { return weather_removed_; }
  void Reset();

 private:
  void FitBoxes(PerceptionTimes& times);

  PipelineConfig config_;
  int threads_ = 1;
  struct Arena;  ///< the TBB arena (pipeline.cpp)
  std::unique_ptr<Arena> arena_;
  Tracker tracker_;
  std::shared_ptr<const DrivableArea> area_;
  uint64_t frame_index_ = 0;  ///< keys the RANSAC generator
  // Buffers reused between frames.
  core::PointCloud deskewed_;
  core::PointCloud filtered_;
  std::vector<int32_t> weather_removed_;
  /// FilterWeather's result for ProcessFiltered: the cloud to process (filtered_ or the input),
  /// the input's size and the filter's time.
  const core::PointCloud* weathered_ = nullptr;
  int input_points_ = 0;
  double weather_ms_ = 0.0;
  WeatherFilterWorkspace weather_ws_;
  Points3f voxels_, non_ground_;
  std::vector<Points3f> point_parts_;
  struct Piece {  ///< a piece of the fused de-skew, region of interest and voxel keys
    Points3f points;
    std::vector<uint64_t> keys;
    std::vector<uint32_t> homes;
  };
  std::vector<Piece> pieces_;
  VoxelWorkspace voxel_ws_;
  GroundWorkspace ground_ws_;
  GroundPlane plane_;
  DbscanWorkspace dbscan_ws_;
  ClusterMergeWorkspace merge_ws_;
  Clusters clusters_;
  std::vector<LShapeWorkspace> lshape_ws_;  ///< one per cluster (clusters fit in parallel)
  std::vector<char> candidate_;             ///< per cluster: passed the box-free rules
  std::vector<BoxFit> cluster_fits_;        ///< per cluster (candidates only)
  std::vector<Outline> outlines_;           ///< per detection: its cluster's (registration.h)
  std::vector<RegistrationWorkspace> outline_ws_;  ///< one per detection (extracted in parallel)
  AzimuthIndex azimuth_index_;  ///< the non-ground points by azimuth (silhouette.h)
  std::vector<BoxFit> fits_, detections_;
};

}  // namespace jointsim::perception
