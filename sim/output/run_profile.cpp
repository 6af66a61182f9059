#include "sim/output/run_profile.h"

#include <cmath>
#include <string>

namespace jointsim::sim {
namespace {

const std::array<StepStage, 10> kStages = {{
    {"lidar_scene", &StepProfile::lidar_scene_ms, StageNeeds::kLidar},
    {"lidar", &StepProfile::lidar_ms, StageNeeds::kLidar},
    {"perception", &StepProfile::perception_ms, StageNeeds::kLidarOrPlanner},
    {"path_generation", &StepProfile::path_generation_ms, StageNeeds::kPlanner},
    {"speed_planning", &StepProfile::speed_planning_ms, StageNeeds::kPlanner},
    {"local_planner", &StepProfile::local_planner_ms, StageNeeds::kPlanner},
    {"control", &StepProfile::control_ms, StageNeeds::kPlanner},
    {"traffic", &StepProfile::traffic_ms, StageNeeds::kAlways},
    {"physics", &StepProfile::physics_ms, StageNeeds::kAlways},
    {"tick", &StepProfile::tick_ms, StageNeeds::kAlways},
}};
constexpr size_t kPerceptionIndex = 2;  // "perception.<stage>" come right after "perception"

bool Has(StageNeeds needs, bool lidar, bool planner) {
  switch (needs) {
    case StageNeeds::kAlways:
      return true;
    case StageNeeds::kLidar:
      return lidar;
    case StageNeeds::kLidarOrPlanner:
      return lidar || planner;
    case StageNeeds::kPlanner:
      return planner;
  }
  return false;
}

}  // namespace

std::span<const StepStage> StepStages() { return kStages; }

RunProfile::RunProfile(bool has_lidar, bool has_planner) {
  static_assert(std::tuple_size_v<decltype(scalar_stages_)> == kStages.size());
  scalar_stages_.fill(-1);
  perception_stages_.fill(-1);
  for (size_t i = 0; i < kStages.size(); ++i) {
    if (Has(kStages[i].needs, has_lidar, has_planner))
      scalar_stages_[i] = profiler_.AddStage(kStages[i].name);
    if (i != kPerceptionIndex || !has_lidar) continue;
    for (size_t k = 0; k < perception_stages_.size(); ++k) {
      perception_stages_[k] =
          profiler_.AddStage("perception." + std::string(perception::kPerceptionStageNames[k]));
    }
  }
}

void RunProfile::Record(const StepProfile& profile) {
  for (size_t i = 0; i < kStages.size(); ++i) {
    const double ms = profile.*kStages[i].ms;
    if (scalar_stages_[i] >= 0 && !std::isnan(ms)) profiler_.Record(scalar_stages_[i], ms);
  }
  for (size_t k = 0; k < perception_stages_.size(); ++k) {
    const double ms = profile.perception_stage_ms[k];
    if (perception_stages_[k] >= 0 && !std::isnan(ms)) profiler_.Record(perception_stages_[k], ms);
  }
}

}  // namespace jointsim::sim
