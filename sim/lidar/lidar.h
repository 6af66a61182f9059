#pragma once
// The spinning lidar: one full revolution per tick, every column's rays traced as Embree
// packets, noise from a counter-based generator keyed by (seed, tick, ray), so the cloud is
// bit-identical for any thread count and any order the columns are traced in. With
// motion_distortion the columns are fired one after another over the revolution while the ego
// and the vehicles move (Embree motion blur: one ray time per column).

#include <cstdint>
#include <memory>
#include <vector>

#include "core/point_cloud.h"
#include "core/pose2.h"
#include "sim/lidar/beam_pattern.h"
#include "sim/lidar/lidar_config.h"
#include "sim/lidar/lidar_scene.h"
#include "sim/lidar/return_model.h"
#include "sim/town/town.h"

struct RTCRayHit16;  // Embree's packet of 16 rays and hits (embree3/rtcore_ray.h)

namespace jointsim::sim {

/// One return. The labels (actor_id, semantic) are ground truth for evaluation: perception must
/// not read them. 44 bytes with no padding, so clouds compare and hash bytewise. Positions are in
/// the lidar (and ego) frame at the moment the point was fired, as a real driver delivers them.
struct LidarPoint {
  float x = 0.0f;  ///< lidar frame, m
  float y = 0.0f;
  float z = 0.0f;
  float x_ego = 0.0f;  ///< ego frame, m
  float y_ego = 0.0f;
  float z_ego = 0.0f;
  float intensity = 0.0f;    ///< [0, 1]: the 8-bit intensity / 255 (return_model.h)
  float azimuth_rad = 0.0f;  ///< the column's azimuth in the lidar frame, [0, 2 pi)
  float t_s = 0.0f;          ///< firing time since the revolution's start (0 without distortion)
  int32_t actor_id = -1;     ///< the vehicle hit, or -1 for static geometry
  uint16_t ring = 0;         ///< 0 is the highest beam
  SemanticClass semantic = SemanticClass::kNone;
  uint8_t reserved = 0;  ///< always 0: keeps the record free of padding bytes
};
static_assert(sizeof(LidarPoint) == 44, "LidarPoint must stay padding-free");

/// The ego's motion over one revolution of duration_s: at T_world_ego_start when the first
/// column is fired, at T_world_ego_end when the revolution ends, on the constant-twist arc
/// between them. Without motion distortion the whole revolution is taken at T_world_ego_end.
struct EgoSweep {
  core::Pose2 T_world_ego_start;
  core::Pose2 T_world_ego_end;
  double duration_s = 0.05;  ///< one revolution: the tick (20 Hz)
};

/// The ego's pose a fraction s in [0, 1] through the sweep: on the constant-twist arc (the SE(2)
/// geodesic) from start to end. A car over 50 ms is such an arc to within millimetres.
core::Pose2 SweepPose(const EgoSweep& sweep, double s);

/// A sweep's start and its twist (the start-to-end motion in its own frame, per unit of s), so
/// that the poses of many fractions share one logarithm: SweepPose(SweepTwistOf(sweep), s) is
/// SweepPose(sweep, s), bit for bit.
struct SweepTwist {
  core::Pose2 T_start;
  double vx = 0.0, vy = 0.0, yaw_rad = 0.0;
};
SweepTwist SweepTwistOf(const EgoSweep& sweep);
core::Pose2 SweepPose(const SweepTwist& twist, double s);

struct LidarScanStats {
  int64_t rays = 0;     ///< traced: columns x channels
  int64_t hits = 0;     ///< rays that hit something within [min_range, max_range]
  int64_t dropped = 0;  ///< hits removed: drop-off, or below the detection threshold
  int64_t points = 0;   ///< returned = hits - dropped + weather
  int64_t weather = 0;  ///< of the points: false returns (fog backscatter, rain drops)
};

/// The perception input of a labelled point: its ego-frame position and intensity, and its age
/// at the revolution's end (revolution_s minus its firing time; revolution_s is 0 for the
/// idealised snapshot). The labels are ground truth for evaluation and are not copied.
inline core::CloudPoint PerceptionPoint(const LidarPoint& p, float revolution_s) {
  return {p.x_ego, p.y_ego, p.z_ego, p.intensity, revolution_s - p.t_s};
}

/// Where a scan's parallel loops run: the lidar's own task arena (of its threads; one thread
/// runs them inline), or the calling thread's arena, for a caller that runs the lidar beside
/// other work in one arena (sim::LidarSensing overlapping perception with the ray cast).
enum class ScanArena { kOwn, kCallers };

class Lidar {
 public:
  /// Throws std::invalid_argument for a bad config (see MakeBeamPattern) or threads < 1.
  explicit Lidar(const LidarConfig& config, int threads = 1);
  ~Lidar();
  Lidar(const Lidar&) = delete;
  Lidar& operator=(const Lidar&) = delete;

  /// One revolution at `tick` while the ego moves as `sweep` says (vehicles as the scene's
  /// instances do). `out` is overwritten, points in column (= firing) order then ring order;
  /// `perception_out`, when given, becomes PerceptionPoint of each of them (the perception
  /// pipeline's input, written in the same parallel pass). Pass the same vectors every tick and
  /// nothing is allocated after the first. The cloud is the same wherever it runs (`arena`).
  LidarScanStats Scan(const LidarScene& scene, const EgoSweep& sweep, int64_t tick, uint64_t seed,
                      std::vector<LidarPoint>* out, core::PointCloud* perception_out = nullptr,
                      ScanArena arena = ScanArena::kOwn);
  /// One revolution from an ego standing at T_world_ego.
  LidarScanStats Scan(const LidarScene& scene, const core::Pose2& T_world_ego, int64_t tick,
                      uint64_t seed, std::vector<LidarPoint>* out) {
    return Scan(scene, EgoSweep{T_world_ego, T_world_ego}, tick, seed, out);
  }
  /// The firing time of `column` as a fraction of the revolution, [0, 1): column / columns, or
  /// 0 for every column without motion distortion.
  double ColumnTime(int column) const;

  const LidarConfig& config() const { return config_; }
  const BeamPattern& pattern() const { return pattern_; }
  int threads() const { return threads_; }

 private:
  struct Arena;
  struct Frame;
  struct ColumnCount {
    int32_t hits = 0;
    int32_t kept = 0;
    int32_t weather = 0;
  };
  struct ColumnPose;
  struct Hits;
  ColumnPose ColumnPoseOf(const Frame& frame, int column) const;
  ColumnCount TraceColumn(const LidarScene& scene, const Frame& frame, int column,
                          LidarPoint* slot) const;
  void RecordHits(const LidarScene& scene, const Frame& frame, Hits& hits, int ring0,
                  const RTCRayHit16& packet, const int* valid, LidarPoint* slot,
                  ColumnCount* count) const;
  void RecordWeatherHits(const LidarScene& scene, const Frame& frame, Hits& hits, int ring0,
                         const RTCRayHit16& packet, const int* valid, LidarPoint* slot,
                         ColumnCount* count) const;
  // Inlined into the hit loops: a call per return, with its ten arguments, cost a sixth of them.
  [[gnu::always_inline]] inline void KeepReturn(const Frame& frame, const Hits& hits, int ring,
                                                float t, float intensity, float noise_scale,
                                                int32_t actor_id, SemanticClass semantic,
                                                LidarPoint* slot, ColumnCount* count) const;
  [[gnu::always_inline]] inline void WritePoint(const Frame& frame, const Hits& hits, int ring,
                                                float range, LidarPoint& p) const;

  LidarConfig config_;
  BeamPattern pattern_;
  ReturnModel return_model_;
  int threads_ = 1;
  int channels_ = 0;
  std::vector<float> cos_elevation_, sin_elevation_;  ///< per ring, padded to whole packets
  std::vector<unsigned> lane_ring_;                   ///< per packet lane: its ring (padded)
  std::vector<int> lane_valid_;                       ///< per packet lane: -1 for a real ring
  std::vector<double> cos_azimuth_, sin_azimuth_;     ///< per column, lidar frame
  std::vector<ColumnCount> column_counts_;
  std::vector<size_t> column_offsets_;  ///< per column: its first point in the cloud
  std::vector<LidarPoint> slots_;       ///< per column, channels records: the traced returns
  std::unique_ptr<Arena> arena_;
};

}  // namespace jointsim::sim
