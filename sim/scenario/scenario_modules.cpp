// Readers for the sections that configure the algorithm modules: perception, planner,
// control. Each maps YAML keys straight onto the module's own config struct (planning::
// PlannerConfig, control::ControllerConfig), field by field, with a range per field.

#include <functional>

#include "sim/scenario/scenario_internal.h"

namespace jointsim::sim::detail {
namespace {

/// A numeric key: where it goes and what range it must be in.
struct NumberKey {
  std::string key;
  double* value;
  std::function<bool(double)> valid;
  std::string requirement;  ///< "must be > 0"
};
struct BoolKey {
  std::string key;
  bool* value;
};

NumberKey Positive(std::string key, double* value) {
  return {std::move(key), value, [](double x) { return x > 0.0; }, "must be > 0"};
}
NumberKey NonNegative(std::string key, double* value) {
  return {std::move(key), value, [](double x) { return x >= 0.0; }, "must be >= 0"};
}
NumberKey Between(std::string key, double* value, double lo, double hi) {
  return {std::move(key), value, [lo, hi](double x) { return x >= lo && x <= hi; },
          "must be in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]"};
}

/// Reads a section made of numbers and booleans only; unknown keys are errors.
void ReadFlatSection(const ReadContext& context, const Field& section,
                     const std::vector<NumberKey>& numbers, const std::vector<BoolKey>& bools) {
  std::vector<std::string> allowed;
  for (const auto& n : numbers) allowed.push_back(n.key);
  for (const auto& b : bools) allowed.push_back(b.key);
  const Fields fields = ReadMap(context, section, allowed);
  for (const auto& n : numbers) {
    if (const Field* f = fields.Find(n.key)) {
      *n.value = ReadDouble(context, *f);
      Require(context, *f, n.valid(*n.value), n.requirement);
    }
  }
  for (const auto& b : bools) {
    if (const Field* f = fields.Find(b.key)) *b.value = ReadBool(context, *f);
  }
}

void ReadGains(const ReadContext& context, const Field& field, control::PidGains& gains) {
  ReadFlatSection(context, field,
                  {NonNegative("kp", &gains.kp), NonNegative("ki", &gains.ki),
                   NonNegative("kd", &gains.kd)},
                  {});
}

}  // namespace

void ReadPerception(const ReadContext& context, const Field& field, PerceptionConfig& perception) {
  const Fields fields = ReadMap(context, field, {"source", "sensing_range_m"});
  if (const Field* f = fields.Find("source")) {
    perception.source = ReadString(context, *f);
    const std::vector<std::string> sources = {"ground_truth"};
    if (perception.source != "ground_truth") {
      Fail(context, *f,
           "unknown source '" + perception.source + "' (allowed: " + JoinNames(sources) + ")");
    }
  }
  if (const Field* f = fields.Find("sensing_range_m")) {
    perception.sensing_range_m = ReadDouble(context, *f);
    Require(context, *f, perception.sensing_range_m > 0.0 && perception.sensing_range_m <= 500.0,
            "must be in (0, 500]");
  }
}

void ReadPlanner(const ReadContext& context, const Field& field, planning::PlannerConfig& p) {
  ReadFlatSection(
      context, field,
      {Positive("mu", &p.mu), Positive("g_mps2", &p.g_mps2),
       Positive("waypoint_spacing_m", &p.waypoint_spacing_m), Positive("f_safe", &p.f_safe),
       NonNegative("min_horizon_m", &p.min_horizon_m),
       NonNegative("min_first_waypoint_gap_m", &p.min_first_waypoint_gap_m),
       Between("resample_step_m", &p.resample_step_m, 0.05, 5.0),
       Between("spline_eval_step_m", &p.spline_eval_step_m, 0.01, 1.0),
       NonNegative("t_est_s", &p.t_est_s), NonNegative("lateral_margin_m", &p.lateral_margin_m),
       NonNegative("lead_min_speed_mps", &p.lead_min_speed_mps),
       Between("same_direction_deg", &p.same_direction_deg, 0.0, 90.0),
       NonNegative("d_buffer_m", &p.d_buffer_m), Positive("v_appr_mps", &p.v_appr_mps),
       NonNegative("w_platoon", &p.w_platoon), Positive("a_max_mps2", &p.a_max_mps2),
       NonNegative("v_init_mps", &p.v_init_mps),
       Positive("comfort_decel_mps2", &p.comfort_decel_mps2),
       Positive("stop_decel_mps2", &p.stop_decel_mps2),
       NonNegative("stop_offset_m", &p.stop_offset_m),
       Positive("lookahead_min_m", &p.lookahead_min_m),
       NonNegative("lookahead_time_s", &p.lookahead_time_s)},
      {{"braking_distance_squared", &p.braking_distance_squared},
       {"path_starts_at_ego", &p.path_starts_at_ego},
       {"use_unconfirmed_obstacles", &p.use_unconfirmed_obstacles},
       {"free_speed_toward_path_end", &p.free_speed_toward_path_end}});
}

void ReadControl(const ReadContext& context, const Field& field, control::ControllerConfig& c) {
  const Fields fields =
      ReadMap(context, field,
              {"longitudinal", "lateral", "max_throttle", "max_brake", "emergency_brake",
               "max_steer", "max_steer_change"});
  if (const Field* f = fields.Find("longitudinal")) ReadGains(context, *f, c.longitudinal);
  if (const Field* f = fields.Find("lateral")) ReadGains(context, *f, c.lateral);
  const std::vector<std::pair<std::string, double*>> limits = {
      {"max_throttle", &c.max_throttle}, {"max_brake", &c.max_brake},
      {"emergency_brake", &c.emergency_brake}, {"max_steer", &c.max_steer},
      {"max_steer_change", &c.max_steer_change}};
  for (const auto& [key, value] : limits) {
    if (const Field* f = fields.Find(key)) {
      *value = ReadDouble(context, *f);
      Require(context, *f, *value > 0.0 && *value <= 1.0, "must be in (0, 1]");
    }
  }
}

}  // namespace jointsim::sim::detail
