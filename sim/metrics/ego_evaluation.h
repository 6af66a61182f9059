#pragma once
// What a tick's record says about the ego's safety (METRICS.md "Planning and safety"), judged
// against ground truth after the step: the vehicle that truly blocks the planned path and the
// gap to it, the lead it follows, phantom and missed blockings with lidar perception, and red
// lights entered. Reads TickRecords only, so it is tested on records built by hand.

#include <cmath>
#include <vector>

#include "core/obstacle.h"
#include "planning/planner_config.h"
#include "sim/tick_record.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_state.h"

namespace jointsim::sim {

struct EgoEvaluation {
  int lead_actor = -1;          ///< the vehicle followed (ground truth), -1 when not following
  double lead_speed_mps = 0.0;  ///< its true speed at the tick's start
  /// Following distance from ground truth: along the ego's path from its front bumper to the
  /// lead's rear bumper. Only meaningful when lead_actor >= 0.
  double gap_m = 0.0;
  /// Following only: gap over the ego's speed after the tick while it moves faster than 1 m/s,
  /// and gap over the closing speed while closing faster than 0.1 m/s; NaN otherwise.
  double time_headway_s = NAN;
  double ttc_s = NAN;
  /// The vehicle that blocks the planned path (any speed case), and the ground-truth gap to it
  /// along the path, bumper to bumper; -1 when nothing blocks (or for the idm ego).
  int blocking_actor = -1;
  double blocking_gap_m = 0.0;
  /// Lidar perception only: the planned path was blocked by a perceived obstacle although no
  /// true vehicle blocks it (phantom), or a true vehicle blocks it and perception saw nothing
  /// in the way (missed); both judged by the same collision check on ground truth.
  bool phantom_blocking = false;
  bool missed_blocking = false;
  bool held_by_red = false;     ///< waiting at (or for) a red light
  bool entered_on_red = false;  ///< crossed a stop line into a junction on red this tick
};

/// What the evaluation needs besides the records: fixed for a run.
struct EgoEvaluationContext {
  const Town* town = nullptr;
  const std::vector<Actor>* actors = nullptr;  ///< index == actor id; their models' sizes
  /// The planner's parameters with the ego's size filled in (PlannerEgo::planner_config()).
  planning::PlannerConfig planner;
  /// Obstacle ids are actor ids (ground-truth perception); else they are track ids and the
  /// true blocker comes from a collision check on ground truth.
  bool obstacles_are_actors = true;
  double sensing_range_m = 60.0;  ///< ground truth's range, for that check
};

class World;
/// The context of a World's run (the scenario's planner and perception source).
EgoEvaluationContext EgoEvaluationContextOf(const World& world);

/// The gap along a path (ego frame, with arc lengths) from the ego's front bumper to the rear
/// bumper of `lead`: the rear bumper's centre projected on the path, less half the ego's length.
double GapAlongPath(const std::vector<Eigen::Vector2d>& path_ego,
                    const std::vector<double>& path_s_m, const core::Pose2& T_world_ego,
                    double ego_length_m, const VehicleState& lead, double lead_length_m);

/// True when the ego left a signalised junction's incoming lane on red during the tick.
bool EnteredOnRed(const Town& town, int lane_before, int lane_after, double t_s);

class EgoEvaluator {
 public:
  explicit EgoEvaluator(EgoEvaluationContext context);
  EgoEvaluation Evaluate(const TickRecord& record);

 private:
  /// The planner's own blocker when obstacles are actors, else the collision check of the same
  /// path on the true vehicles (-1: none); sets the phantom/missed flags.
  int TrueBlockingActor(const TickRecord& record, EgoEvaluation& evaluation);

  EgoEvaluationContext context_;
  core::Obstacles true_obstacles_;  ///< reused between ticks
};

}  // namespace jointsim::sim
