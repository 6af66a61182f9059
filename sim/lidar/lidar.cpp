#include "sim/lidar/lidar.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/random.h"
#include "sim/lidar/embree_handles.h"
#include "sim/lidar/range_noise.h"

namespace jointsim::sim {
namespace {

constexpr int kPacket = 16;
constexpr int kColumnsPerTask = 8;
constexpr int kColumnsPerCopy = 64;  ///< columns per task of the copy into the cloud
constexpr int kMaxChannels = 512;

// Sub-streams of the (seed, tick) generator; each is indexed by the ray number.
enum class NoiseStream : uint64_t { kRange = 0, kDropout = 1, kIntensityDrop = 2 };

core::CounterRng TickRng(uint64_t seed, int64_t tick, NoiseStream stream) {
  return core::CounterRng(seed, core::RandomPurpose::kLidarNoise,
                          static_cast<uint64_t>(tick) * 4 + static_cast<uint64_t>(stream));
}

// The yaw of the last moving instance hit, at a column's ray time: the column's rays share the
// time, so its cosine and sine are computed once per instance (the same bits).
struct TurnedInstance {
  const LidarScene::InstanceLabel* label = nullptr;
  float time = 0.0f, cos_yaw = 1.0f, sin_yaw = 0.0f;
};

}  // namespace

struct Lidar::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

// Everything a column needs that is fixed for one scan.
struct Lidar::Frame {
  EgoSweep sweep;
  SweepTwist twist;            ///< of sweep, for the columns' poses
  float still_time;            ///< the ray time of every column without motion distortion
  float cos_mount, sin_mount;  ///< lidar frame -> ego frame
  core::CounterRng range_rng, dropout_rng, intensity_rng;
  WeatherKey weather_key;  ///< the return model's draws, by (seed, tick) then ray
};

// What the hits of one column share.
struct Lidar::Hits {
  uint64_t first_ray;              ///< the noise generators' index of the column's ring 0
  double azimuth_rad;              ///< lidar frame
  float cos_az, sin_az;            ///< of azimuth_rad
  float t_s;                       ///< firing time since the revolution's start
  float normal[kMaxChannels + 1];  ///< standard normal range-noise draws by ring
  TurnedInstance turned;
};

// Where the lidar is when one column is fired.
struct Lidar::ColumnPose {
  float origin[3];          ///< lidar position, world frame
  double cos_yaw, sin_yaw;  ///< lidar frame -> world frame
  float ray_time;           ///< Embree's time in [0, 1] over the revolution
  float t_s;                ///< since the revolution's start
};

namespace {

// [dx dy]^T = V(theta) [vx vy]^T with V = [A -B; B A], A = sin(theta)/theta,
// B = (1 - cos(theta))/theta (series below 1e-6 rad).
void VMatrix(double theta, double* a, double* b) {
  if (std::abs(theta) < 1e-6) {
    *a = 1.0 - theta * theta / 6.0;
    *b = 0.5 * theta;
  } else {
    *a = std::sin(theta) / theta;
    *b = (1.0 - std::cos(theta)) / theta;
  }
}

}  // namespace

SweepTwist SweepTwistOf(const EgoSweep& sweep) {
  // Log(T_a^-1 T_b): the twist that carries the start to the end in unit time.
  const core::Pose2& T_a = sweep.T_world_ego_start;
  const core::Pose2 delta = T_a.inverse() * sweep.T_world_ego_end;
  double a = 0.0, b = 0.0;
  VMatrix(delta.yaw_rad, &a, &b);
  const double det = a * a + b * b;
  return {T_a, (a * delta.x_m + b * delta.y_m) / det, (-b * delta.x_m + a * delta.y_m) / det,
          delta.yaw_rad};
}

core::Pose2 SweepPose(const SweepTwist& twist, double s) {
  // T_a Exp(s Log(T_a^-1 T_b)): the SE(2) geodesic.
  const double theta = s * twist.yaw_rad;
  double a = 0.0, b = 0.0;
  VMatrix(theta, &a, &b);
  return twist.T_start *
         core::Pose2{s * (a * twist.vx - b * twist.vy), s * (b * twist.vx + a * twist.vy), theta};
}

core::Pose2 SweepPose(const EgoSweep& sweep, double s) { return SweepPose(SweepTwistOf(sweep), s); }

Lidar::Lidar(const LidarConfig& config, int threads)
    : config_(config),
      pattern_(MakeBeamPattern(config)),
      return_model_(config.weather, config.materials, config.min_range_m, config.max_range_m,
                    config.attenuation_per_m),
      threads_(threads) {
  if (threads < 1)
    throw std::invalid_argument("lidar: threads = " + std::to_string(threads) + ", must be >= 1");
  channels_ = static_cast<int>(pattern_.elevations_rad.size());
  if (channels_ > kMaxChannels) {
    throw std::invalid_argument("lidar.channels = " + std::to_string(channels_) + ": at most " +
                                std::to_string(kMaxChannels));
  }
  // Per lane of the column's packets: the rings padded to whole packets with copies of the last
  // one (inactive lanes still get a real ray: see TraceColumn).
  for (int lane = 0; lane < (channels_ + kPacket - 1) / kPacket * kPacket; ++lane) {
    const int ring = std::min(lane, channels_ - 1);
    const double e = pattern_.elevations_rad[static_cast<size_t>(ring)];
    cos_elevation_.push_back(static_cast<float>(std::cos(e)));
    sin_elevation_.push_back(static_cast<float>(std::sin(e)));
    lane_ring_.push_back(static_cast<unsigned>(ring));
    lane_valid_.push_back(lane < channels_ ? -1 : 0);
  }
  for (const double a : pattern_.azimuths_rad) {
    cos_azimuth_.push_back(std::cos(a));
    sin_azimuth_.push_back(std::sin(a));
  }
  if (return_model_.weather_active() &&
      static_cast<int64_t>(channels_) * config_.columns > kMaxWeatherRays) {
    throw std::invalid_argument("lidar: " + std::to_string(channels_) + " x " +
                                std::to_string(config_.columns) + " rays with weather: at most " +
                                std::to_string(kMaxWeatherRays));
  }
  column_counts_.resize(static_cast<size_t>(config_.columns));
  arena_ = std::make_unique<Arena>(threads);
}

Lidar::~Lidar() = default;

double Lidar::ColumnTime(int column) const {
  return config_.motion_distortion ? static_cast<double>(column) / config_.columns : 0.0;
}

Lidar::ColumnPose Lidar::ColumnPoseOf(const Frame& frame, int column) const {
  const double s = ColumnTime(column);
  // Without distortion: the whole revolution at its end, computed exactly as before the spin was
  // modelled (the clouds stay byte for byte the same).
  const core::Pose2 T_world_ego =
      config_.motion_distortion ? SweepPose(frame.twist, s) : frame.sweep.T_world_ego_end;
  const core::Pose2 T_ego_lidar{config_.mount_x_m, config_.mount_y_m, config_.mount_yaw_rad};
  const core::Pose2 T_world_lidar = T_world_ego * T_ego_lidar;
  return {{static_cast<float>(T_world_lidar.x_m), static_cast<float>(T_world_lidar.y_m),
           static_cast<float>(config_.mount_z_m)},
          std::cos(T_world_lidar.yaw_rad),
          std::sin(T_world_lidar.yaw_rad),
          config_.motion_distortion ? static_cast<float>(s) : frame.still_time,
          static_cast<float>(s * frame.sweep.duration_s)};
}

LidarScanStats Lidar::Scan(const LidarScene& scene, const EgoSweep& sweep, int64_t tick,
                           uint64_t seed, std::vector<LidarPoint>* out,
                           core::PointCloud* perception_out, ScanArena arena) {
  // A motion-blurred scene without distortion is seen at the revolution's end (time 1), where
  // its instances stand at the tick's time; a static scene ignores the time.
  const Frame frame{sweep,
                    SweepTwistOf(sweep),
                    scene.motion_blur() ? 1.0f : 0.0f,
                    static_cast<float>(std::cos(config_.mount_yaw_rad)),
                    static_cast<float>(std::sin(config_.mount_yaw_rad)),
                    TickRng(seed, tick, NoiseStream::kRange),
                    TickRng(seed, tick, NoiseStream::kDropout),
                    TickRng(seed, tick, NoiseStream::kIntensityDrop),
                    WeatherKeyOf(core::CounterRng(seed, core::RandomPurpose::kLidarWeather,
                                                  static_cast<uint64_t>(tick)))};
  const int columns = config_.columns;
  const auto slot_size = static_cast<size_t>(channels_);
  // Every column writes its returns into its own slot, then the slots are copied in column
  // order into the cloud (and the perception input): the output does not depend on who traced
  // what. Both passes run on the lidar's threads.
  slots_.resize(static_cast<size_t>(columns) * slot_size);
  LidarPoint* slots = slots_.data();
  auto trace = [&](const tbb::blocked_range<int>& range) {
    const lidar_detail::ScopedFlushToZero ftz;
    for (int c = range.begin(); c != range.end(); ++c) {
      column_counts_[static_cast<size_t>(c)] =
          TraceColumn(scene, frame, c, slots + static_cast<size_t>(c) * slot_size);
    }
  };
  LidarScanStats stats;
  stats.rays = static_cast<int64_t>(columns) * channels_;
  column_offsets_.resize(static_cast<size_t>(columns));
  const auto count = [&] {
    size_t kept = 0;
    for (int c = 0; c < columns; ++c) {
      const ColumnCount& n = column_counts_[static_cast<size_t>(c)];
      column_offsets_[static_cast<size_t>(c)] = kept;
      kept += static_cast<size_t>(n.kept);
      stats.hits += n.hits;
      stats.weather += n.weather;
    }
    out->resize(kept);
    if (perception_out) perception_out->resize(kept);
    return kept;
  };
  const auto end_s = static_cast<float>(sweep.duration_s);
  auto copy = [&](const tbb::blocked_range<int>& range) {
    for (int c = range.begin(); c != range.end(); ++c) {
      const LidarPoint* slot = slots + static_cast<size_t>(c) * slot_size;
      const auto kept = static_cast<size_t>(column_counts_[static_cast<size_t>(c)].kept);
      const size_t at = column_offsets_[static_cast<size_t>(c)];
      std::copy(slot, slot + kept, out->data() + at);
      if (perception_out) {
        core::CloudPoint* ego = perception_out->data() + at;
        for (size_t k = 0; k < kept; ++k) ego[k] = PerceptionPoint(slot[k], end_s);
      }
    }
  };
  size_t kept = 0;
  const auto in_parallel = [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, columns, kColumnsPerTask), trace,
                      tbb::simple_partitioner());
    kept = count();
    tbb::parallel_for(tbb::blocked_range<int>(0, columns, kColumnsPerCopy), copy,
                      tbb::simple_partitioner());
  };
  if (arena == ScanArena::kCallers) {
    in_parallel();
  } else if (threads_ == 1) {
    trace(tbb::blocked_range<int>(0, columns));
    kept = count();
    copy(tbb::blocked_range<int>(0, columns));
  } else {
    arena_->arena.execute(in_parallel);
  }
  stats.points = static_cast<int64_t>(kept);
  stats.dropped = stats.hits - (stats.points - stats.weather);
  return stats;
}

// The rays of one column in packets of 16 (the column's rays share an origin, a time and are
// close in direction: Embree's coherent mode), then one record per kept return.
Lidar::ColumnCount Lidar::TraceColumn(const LidarScene& scene, const Frame& frame, int column,
                                      LidarPoint* slot) const {
  const ColumnPose pose = ColumnPoseOf(frame, column);
  const auto col = static_cast<size_t>(column);
  const double azimuth = pattern_.azimuths_rad[col];
  const double cos_az = cos_azimuth_[col], sin_az = sin_azimuth_[col];
  // World-frame azimuth of the column, rotated in double so every thread rounds alike.
  const auto cos_w = static_cast<float>(cos_az * pose.cos_yaw - sin_az * pose.sin_yaw);
  const auto sin_w = static_cast<float>(sin_az * pose.cos_yaw + cos_az * pose.sin_yaw);
  const auto tnear = static_cast<float>(config_.min_range_m);
  const auto tfar = static_cast<float>(config_.max_range_m);
  const auto stddev = static_cast<float>(config_.range_stddev_m);
  const auto first_ray = static_cast<uint64_t>(column) * static_cast<uint64_t>(channels_);

  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[kPacket];
  Hits hits{first_ray, azimuth, static_cast<float>(cos_az), static_cast<float>(sin_az), pose.t_s,
            {},        {}};
  ColumnCount count;
  if (stddev > 0.0f)
    lidar_detail::FillStandardNormals(frame.range_rng, first_ray, channels_, hits.normal);
  for (int ring0 = 0; ring0 < channels_; ring0 += kPacket) {
    // Lanes past the last ring are inactive but filled with a real ray all the same: the AVX2
    // kernels split the packet in two and check every lane of a half (an Embree assert fired on
    // uninitialised lanes of a 1-channel pattern). The per-lane tables are padded for it, so
    // this loop has no branch and vectorises.
    const auto lane0 = static_cast<size_t>(ring0);
    const float* ce = cos_elevation_.data() + lane0;
    const float* se = sin_elevation_.data() + lane0;
    const unsigned* ring = lane_ring_.data() + lane0;
    const int* lane_valid = lane_valid_.data() + lane0;
    for (int i = 0; i < kPacket; ++i) {
      valid[i] = lane_valid[i];
      packet.ray.org_x[i] = pose.origin[0];
      packet.ray.org_y[i] = pose.origin[1];
      packet.ray.org_z[i] = pose.origin[2];
      packet.ray.dir_x[i] = ce[i] * cos_w;
      packet.ray.dir_y[i] = ce[i] * sin_w;
      packet.ray.dir_z[i] = se[i];
      packet.ray.tnear[i] = tnear;
      packet.ray.tfar[i] = tfar;
      packet.ray.time[i] = pose.ray_time;
      packet.ray.mask[i] = 0xFFFFFFFFu;
      packet.ray.id[i] = ring[i];
      packet.ray.flags[i] = 0;
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, scene.rtc_scene(), &context, &packet);
    RecordHits(scene, frame, hits, ring0, packet, valid, slot, &count);
  }
  return count;
}

// A return that reached the sensor: CARLA's general drop-off, then its intensity drop-off (keep
// with probability rising linearly from 1 - zero_intensity_drop at intensity 0 to 1 at the
// limit); a kept one gets Gaussian noise along the ray and its record.
void Lidar::KeepReturn(const Frame& frame, const Hits& hits, int ring, float t, float intensity,
                       float noise_scale, int32_t actor_id, SemanticClass semantic,
                       LidarPoint* slot, ColumnCount* count) const {
  const uint64_t ray = hits.first_ray + static_cast<uint64_t>(ring);
  if (config_.dropout_rate > 0.0 && frame.dropout_rng.Uniform(ray) < config_.dropout_rate) return;
  const IntensityDropoffConfig& dropoff = config_.intensity_dropoff;
  if (dropoff.enabled && intensity < dropoff.limit) {
    const double keep = 1.0 - dropoff.zero_intensity_drop * (1.0 - intensity / dropoff.limit);
    if (frame.intensity_rng.Uniform(ray) >= keep) return;
  }
  count->weather += semantic == SemanticClass::kWeather ? 1 : 0;
  const auto stddev = static_cast<float>(config_.range_stddev_m);
  const float range = stddev > 0.0f ? t + noise_scale * stddev * hits.normal[ring] : t;
  LidarPoint& p = slot[count->kept++];
  WritePoint(frame, hits, ring, range, p);
  p.intensity = intensity;
  p.actor_id = actor_id;
  p.semantic = semantic;
}

// A return's record (its intensity and labels are the caller's): the point in the lidar frame of
// its firing time and in the ego frame.
void Lidar::WritePoint(const Frame& frame, const Hits& hits, int ring, float range,
                       LidarPoint& p) const {
  const float cos_az = hits.cos_az, sin_az = hits.sin_az;
  const float ce = cos_elevation_[static_cast<size_t>(ring)];
  p.x = range * ce * cos_az;
  p.y = range * ce * sin_az;
  p.z = range * sin_elevation_[static_cast<size_t>(ring)];
  p.x_ego = frame.cos_mount * p.x - frame.sin_mount * p.y + static_cast<float>(config_.mount_x_m);
  p.y_ego = frame.sin_mount * p.x + frame.cos_mount * p.y + static_cast<float>(config_.mount_y_m);
  p.z_ego = p.z + static_cast<float>(config_.mount_z_m);
  p.azimuth_rad = static_cast<float>(hits.azimuth_rad);
  p.t_s = hits.t_s;
  p.ring = static_cast<uint16_t>(ring);
  p.reserved = 0;
}

// The cosine of the angle between a hit's ray and the surface normal, in the world frame
// (Embree reports the normal in the instance's object space; a moving instance is turned by its
// yaw at the ray's time).
[[gnu::always_inline]] static inline float CosIncidence(const LidarScene& scene,
                                                        const LidarScene::InstanceLabel& label,
                                                        const RTCRayHit16& packet, int i,
                                                        TurnedInstance& turned) {
  float cos_yaw = label.cos_yaw, sin_yaw = label.sin_yaw;
  if (scene.motion_blur() && label.yaw_change_rad != 0.0f) {  // the instance's yaw at the hit
    const float time = packet.ray.time[i];
    if (turned.label != &label || turned.time != time) {
      const float yaw = label.yaw_start_rad + time * label.yaw_change_rad;
      turned = {&label, time, std::cos(yaw), std::sin(yaw)};
    }
    cos_yaw = turned.cos_yaw;
    sin_yaw = turned.sin_yaw;
  }
  const float ng_x = packet.hit.Ng_x[i], ng_y = packet.hit.Ng_y[i], ng_z = packet.hit.Ng_z[i];
  const float nx = cos_yaw * ng_x - sin_yaw * ng_y;
  const float ny = sin_yaw * ng_x + cos_yaw * ng_y;
  const float n_dot_d =
      nx * packet.ray.dir_x[i] + ny * packet.ray.dir_y[i] + ng_z * packet.ray.dir_z[i];
  const float n_norm = std::sqrt(ng_x * ng_x + ng_y * ng_y + ng_z * ng_z);
  return n_norm > 0.0f ? std::min(1.0f, std::abs(n_dot_d) / n_norm) : 0.0f;
}

// One record per kept return of a traced packet, appended to the column's slot.
void Lidar::RecordHits(const LidarScene& scene, const Frame& frame, Hits& hits, int ring0,
                       const RTCRayHit16& packet, const int* valid, LidarPoint* slot,
                       ColumnCount* count) const {
  if (return_model_.weather_active()) {
    RecordWeatherHits(scene, frame, hits, ring0, packet, valid, slot, count);
    return;
  }
  const auto attenuation = static_cast<float>(config_.attenuation_per_m);
  const bool materials = config_.materials.enabled;
  for (int i = 0; i < kPacket; ++i) {
    const bool hit = packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    if (valid[i] == 0 || !hit) continue;
    ++count->hits;
    const int ring = ring0 + i;
    float t = packet.ray.tfar[i];
    const LidarScene::InstanceLabel& label = scene.label(packet.hit.instID[0][i]);
    const SemanticClass semantic =
        label.actor_id < 0 ? scene.static_semantic(packet.hit.geomID[i]) : label.semantic;
    const float cos_incidence = CosIncidence(scene, label, packet, i, hits.turned);
    // The materials model's intensity (return_model.h), or CARLA's.
    float intensity;
    if (materials) {
      const float reflectivity =
          scene.Reflectivity(label, packet.hit.geomID[i], packet.hit.primID[i]);
      const RayReturn r = return_model_.Evaluate(t, cos_incidence, reflectivity);
      if (r.kind == RayReturn::Kind::kLost) continue;
      intensity = r.intensity;
    } else {
      intensity = cos_incidence * std::exp(-attenuation * t);
    }
    KeepReturn(frame, hits, ring, t, intensity, 1.0f, label.actor_id, semantic, slot, count);
  }
}

// RecordHits with weather on: the packet's rays go through the return model together
// (ReturnModel::EvaluateWeather), then one record per kept return.
void Lidar::RecordWeatherHits(const LidarScene& scene, const Frame& frame, Hits& hits, int ring0,
                              const RTCRayHit16& packet, const int* valid, LidarPoint* slot,
                              ColumnCount* count) const {
  const bool echoes_without_hit = return_model_.false_returns_active();
  WeatherRays rays;
  int32_t actor_id[kPacket];
  SemanticClass semantic[kPacket];
  for (int i = 0; i < kPacket; ++i) {
    const bool hit = packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    const bool active = valid[i] != 0 && (hit || echoes_without_hit);
    count->hits += valid[i] != 0 && hit ? 1 : 0;
    rays.active[i] = active ? 1 : 0;
    rays.hit[i] = active && hit ? 1 : 0;
    rays.ray[i] = static_cast<uint32_t>(hits.first_ray) + static_cast<uint32_t>(ring0 + i);
    rays.range_m[i] = packet.ray.tfar[i];
    rays.cos_incidence[i] = 0.0f;
    rays.reflectivity[i] = 0.0f;
    actor_id[i] = -1;
    semantic[i] = SemanticClass::kNone;
    if (active && hit) {
      const LidarScene::InstanceLabel& label = scene.label(packet.hit.instID[0][i]);
      actor_id[i] = label.actor_id;
      semantic[i] =
          label.actor_id < 0 ? scene.static_semantic(packet.hit.geomID[i]) : label.semantic;
      rays.cos_incidence[i] = CosIncidence(scene, label, packet, i, hits.turned);
      rays.reflectivity[i] = scene.Reflectivity(label, packet.hit.geomID[i], packet.hit.primID[i]);
    }
  }
  return_model_.EvaluateWeather(frame.weather_key, rays);
  for (int i = 0; i < kPacket; ++i) {
    const auto kind = static_cast<RayReturn::Kind>(rays.kind[i]);
    if (kind == RayReturn::Kind::kLost) continue;
    const bool weather = kind == RayReturn::Kind::kWeather;
    KeepReturn(frame, hits, ring0 + i, rays.out_range_m[i], rays.intensity[i], rays.noise_scale[i],
               weather ? -1 : actor_id[i], weather ? SemanticClass::kWeather : semantic[i], slot,
               count);
  }
}

}  // namespace jointsim::sim
