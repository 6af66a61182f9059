#include "sim/sensing/sensing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace jointsim::sim {
namespace {

constexpr int kMaxLatencyTicks = 1000;
// Beyond the lidar's range: its mount on the ego and a truck's half-diagonal (under 5 m), and
// more than the 2 m either moves in a tick.
constexpr double kReachMarginM = 15.0;

perception::PipelineConfig PipelineConfigOf(const Scenario& scenario) {
  perception::PipelineConfig config = scenario.perception.pipeline;
  config.ground.seed = scenario.seed;  // RANSAC draws are keyed by the scenario's seed
  // The L-shape stage completes boxes away from the sensor and tells ends seen end-on by the
  // line of sight from it: the lidar's mount, not the ego's centre.
  config.lshape.sensor_xy_ego = {scenario.lidar.mount_x_m, scenario.lidar.mount_y_m};
  config.classifier.sensor_z_m = scenario.lidar.mount_z_m;
  // The weather filter's radius grows with range over the lidar's azimuth step (DROR).
  config.weather_filter.sensor_xy_ego = config.lshape.sensor_xy_ego;
  config.tracker.sensor_xy_ego = config.lshape.sensor_xy_ego;
  config.weather_filter.azimuth_step_rad = 2.0 * 3.14159265358979323846 / scenario.lidar.columns;
  // The odometry's speed is the rear axle's (RearAxleSpeed, in World::Sense); the ego frame is the
  // body centre, half a wheelbase ahead of it in the planner ego's bicycle model. The IDM
  // driver's body moves along its heading.
  const VehicleModel* ego_model = FindVehicleModel(scenario.ego.model);
  config.tracker.ego_lever_arm_m =
      scenario.ego.driver == EgoDriver::kPlanner && ego_model ? 0.5 * ego_model->wheelbase_m : 0.0;
  return config;
}

// The town's lanes (roads and junction connectors) as the map filter sees them.
std::shared_ptr<const perception::DrivableArea> DrivableAreaOf(
    const Town& town, const perception::MapFilterConfig& config) {
  if (!config.enabled) return nullptr;
  std::vector<perception::LaneStrip> strips;
  strips.reserve(town.lanes.size());
  for (const Lane& lane : town.lanes) {
    if (lane.centre.empty()) continue;
    strips.push_back({lane.centre.points(), lane.width_m});
  }
  return std::make_shared<const perception::DrivableArea>(strips, config.margin_m, config.cell_m);
}

}  // namespace

void ToPerceptionCloud(const std::vector<LidarPoint>& cloud, double revolution_s,
                       core::PointCloud& out) {
  out.resize(cloud.size());
  const auto end_s = static_cast<float>(revolution_s);
  for (size_t i = 0; i < cloud.size(); ++i) out[i] = PerceptionPoint(cloud[i], end_s);
}

VehicleState StateBefore(const VehicleState& now, double dt_s) {
  VehicleState before = now;
  before.T_world_vehicle.x_m -= now.velocity_world_mps.x() * dt_s;
  before.T_world_vehicle.y_m -= now.velocity_world_mps.y() * dt_s;
  return before;
}

int NearestGroundTruthVehicle(const Eigen::Vector2d& centre_ego,
                              const std::vector<VehicleState>& vehicles, int ego,
                              double max_distance_m) {
  const core::Pose2 T_ego_world = vehicles[static_cast<size_t>(ego)].T_world_vehicle.inverse();
  int best = -1;
  double best_distance = max_distance_m;
  for (size_t i = 0; i < vehicles.size(); ++i) {
    if (static_cast<int>(i) == ego) continue;
    const Eigen::Vector2d c_ego = T_ego_world * vehicles[i].T_world_vehicle.translation();
    const double distance = (c_ego - centre_ego).norm();
    if (distance < best_distance) {  // strict: ties keep the lower actor id
      best_distance = distance;
      best = static_cast<int>(i);
    }
  }
  return best;
}

double YawRateFromHeadings(double yaw_before_rad, double yaw_now_rad, double dt_s) {
  return core::WrapAngle(yaw_now_rad - yaw_before_rad) / dt_s;
}

LidarSensing::LidarSensing(const Scenario& scenario, const Town& town, int threads)
    : seed_(scenario.seed),
      latency_ticks_(scenario.perception.latency_ticks),
      revolution_s_(scenario.lidar.motion_distortion ? scenario.dt_s : 0.0),
      reach_m_(scenario.lidar.max_range_m + kReachMarginM),
      scene_(town, LoadVehicleMeshes(VehicleModels()), scenario.lidar.motion_distortion,
             scenario.lidar.materials.reflectivity),
      lidar_(scenario.lidar, threads),
      pipeline_(PipelineConfigOf(scenario), threads) {
  pipeline_.SetDrivableArea(DrivableAreaOf(town, scenario.perception.pipeline.map_filter));
  if (latency_ticks_ < 0 || latency_ticks_ > kMaxLatencyTicks) {
    throw std::invalid_argument("perception.latency_ticks must be in [0, 1000], got " +
                                std::to_string(latency_ticks_));
  }
  outputs_.resize(static_cast<size_t>(latency_ticks_) + 1);
  if (latency_ticks_ >= 1 && threads >= 2)
    overlap_arena_ = std::make_unique<tbb::task_arena>(threads);
}

LidarSensing::~LidarSensing() {
  // A scan's perception may still be running beside the caller (ScanAndPerceive); what it
  // might throw has no one left to hear it.
  if (overlap_arena_) {
    try {
      overlap_arena_->execute([&] { overlap_group_.wait(); });
    } catch (...) {
    }
  }
}

void LidarSensing::UpdateScene(const std::vector<VehicleState>& before,
                               const std::vector<VehicleState>& now,
                               const std::vector<Actor>& actors) {
  const auto ego =
      std::find_if(actors.begin(), actors.end(), [](const Actor& a) { return a.id == 0; });
  const size_t e = static_cast<size_t>(ego - actors.begin());
  const auto out_of_reach = [&](size_t i) {
    if (ego == actors.end()) return false;
    const auto gap = [](const VehicleState& a, const VehicleState& b) {
      return (a.T_world_vehicle.translation() - b.T_world_vehicle.translation()).norm();
    };
    // At both ends of the tick; in between it can be nearer by their motion, which the
    // margin covers.
    return std::min(gap(before[i], before[e]), gap(now[i], now[e])) > reach_m_;
  };
  for (size_t i = 0; i < actors.size(); ++i) {
    if (actors[i].id == 0) continue;  // the lidar sits on the ego: it never sees its own body
    if (out_of_reach(i)) {
      scene_.HideVehicle(actors[i].id);
      continue;
    }
    scene_.SetVehicleMotion(actors[i].id, before[i].T_world_vehicle, now[i].T_world_vehicle,
                            *actors[i].model);
    scene_.SetVehiclePaint(actors[i].id, PaintForActor(seed_, actors[i].id));
  }
  scene_.Commit();
}

const LidarScanStats& LidarSensing::Scan(const core::Pose2& T_world_ego_before,
                                         const core::Pose2& T_world_ego, int64_t tick) {
  const EgoSweep sweep{T_world_ego_before, T_world_ego, revolution_s_};
  stats_ = lidar_.Scan(scene_, sweep, tick, seed_, &cloud_, &clouds_ego_[current_]);
  cloud_tick_ = tick;
  return stats_;
}

LidarSensing::Perceived LidarSensing::Perceive(double ego_speed_mps, double ego_yaw_rate_radps,
                                               double dt_s, const core::Pose2& T_world_ego) {
  const size_t slots = outputs_.size();
  frame_ = pipeline_.Process(clouds_ego_[current_], ego_speed_mps, ego_yaw_rate_radps, dt_s,
                             &T_world_ego);
  outputs_[static_cast<size_t>(frames_) % slots] = frame_.obstacles;
  ++frames_;
  // DESIGN.md: latency_ticks hands the planner the output of an earlier tick (deterministically
  // modelling the paper's asynchronous perception node).
  if (frames_ <= latency_ticks_) return {frame_, none_};
  return {frame_, outputs_[static_cast<size_t>(frames_ - 1 - latency_ticks_) % slots]};
}

LidarSensing::Overlapped LidarSensing::ScanAndPerceive(const core::Pose2& T_world_ego_before,
                                                       const core::Pose2& T_world_ego, int64_t tick,
                                                       double ego_speed_mps,
                                                       double ego_yaw_rate_radps, double dt_s) {
  if (!overlap_arena_)
    throw std::logic_error("LidarSensing::ScanAndPerceive without overlaps_perception()");
  const size_t slots = outputs_.size();
  const bool previous = pending_.has_value();  // a scan whose perception is running
  // The previous scan's input stays in its buffer (FilterWeather left the pipeline a pointer
  // into it, or into its own filtered copy) while its perception runs; this scan writes the
  // other.
  current_ ^= 1;
  const EgoSweep sweep{T_world_ego_before, T_world_ego, revolution_s_};
  double scan_ms = 0.0;
  overlap_arena_->execute([&] {
    const auto start = std::chrono::steady_clock::now();
    stats_ = lidar_.Scan(scene_, sweep, tick, seed_, &cloud_, &clouds_ego_[current_],
                         ScanArena::kCallers);
    scan_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    overlap_group_.wait();  // the previous scan's perception (rethrows what it threw)
    // This scan's weather filter now, so that weather_removed() is its own; the rest of its
    // perception runs from here until the next scan has been cast, beside the planner,
    // traffic, physics, the run's outputs and the next scan.
    pipeline_.FilterWeather(clouds_ego_[current_]);
  });
  cloud_tick_ = tick;
  pending_ = Pending{ego_speed_mps, ego_yaw_rate_radps, dt_s, T_world_ego};
  // frames_ scans processed: those before this one. The planner's is latency_ticks before it,
  // as in Perceive (which would have processed this one too).
  const Overlapped overlapped{frames_ < latency_ticks_
                                  ? none_
                                  : outputs_[static_cast<size_t>(frames_ - latency_ticks_) % slots],
                              previous ? std::optional(frame_.times) : std::nullopt, scan_ms};
  overlap_arena_->enqueue(overlap_group_.defer([this, slots] {
    frame_ = pipeline_.ProcessFiltered(pending_->ego_speed_mps, pending_->ego_yaw_rate_radps,
                                       pending_->dt_s, &pending_->T_world_ego);
    outputs_[static_cast<size_t>(frames_) % slots] = frame_.obstacles;
    ++frames_;
  }));
  return overlapped;
}

}  // namespace jointsim::sim
