// Readers for the sections that configure the modules: perception (with the pipeline's
// stages), lidar, planner, control, render. Each maps YAML keys straight onto the module's own
// config struct (perception::PipelineConfig, LidarConfig, planning::PlannerConfig,
// control::ControllerConfig, RenderConfig), field by field, with a range per field.

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "sim/lidar/beam_pattern.h"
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
/// An integer key and its inclusive range.
struct IntKey {
  std::string key;
  int* value;
  int min;
  int max;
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

/// Reads the listed keys of an already read map.
void ReadKeys(const ReadContext& context, const Fields& fields,
              const std::vector<NumberKey>& numbers, const std::vector<BoolKey>& bools,
              const std::vector<IntKey>& ints) {
  for (const auto& n : numbers) {
    if (const Field* f = fields.Find(n.key)) {
      *n.value = ReadDouble(context, *f);
      Require(context, *f, n.valid(*n.value), n.requirement);
    }
  }
  for (const auto& i : ints) {
    if (const Field* f = fields.Find(i.key)) {
      *i.value = ReadInt(context, *f);
      Require(context, *f, *i.value >= i.min && *i.value <= i.max,
              "must be in [" + std::to_string(i.min) + ", " + std::to_string(i.max) + "]");
    }
  }
  for (const auto& b : bools) {
    if (const Field* f = fields.Find(b.key)) *b.value = ReadBool(context, *f);
  }
}

/// Reads a section made of numbers and booleans only; unknown keys are errors.
void ReadFlatSection(const ReadContext& context, const Field& section,
                     const std::vector<NumberKey>& numbers, const std::vector<BoolKey>& bools,
                     const std::vector<IntKey>& ints = {}) {
  std::vector<std::string> allowed;
  for (const auto& n : numbers) allowed.push_back(n.key);
  for (const auto& b : bools) allowed.push_back(b.key);
  for (const auto& i : ints) allowed.push_back(i.key);
  ReadKeys(context, ReadMap(context, section, allowed), numbers, bools, ints);
}

void ReadGains(const ReadContext& context, const Field& field, control::PidGains& gains) {
  ReadFlatSection(
      context, field,
      {NonNegative("kp", &gains.kp), NonNegative("ki", &gains.ki), NonNegative("kd", &gains.kd)},
      {});
}

// The perception pipeline's stages (perception/pipeline.h), one sub-section each.
void ReadPipeline(const ReadContext& context, const Fields& fields, perception::PipelineConfig& p) {
  if (const Field* f = fields.Find("roi")) {
    perception::RoiConfig& r = p.roi;
    ReadFlatSection(
        context, *f,
        {Positive("radius_m", &r.radius_m), Between("x_min_m", &r.x_min_m, -500, 0),
         Between("x_max_m", &r.x_max_m, 0, 500),
         Between("y_half_width_m", &r.y_half_width_m, 0, 500),
         Between("z_min_m", &r.z_min_m, -10, 10), Between("z_max_m", &r.z_max_m, -10, 10),
         NonNegative("ego_half_length_m", &r.ego_half_length_m),
         NonNegative("ego_half_width_m", &r.ego_half_width_m)},
        {{"circular", &r.circular}});
    if (r.z_min_m >= r.z_max_m) Fail(context, *f, "z_min_m must be below z_max_m");
  }
  if (const Field* f = fields.Find("voxel")) {
    ReadFlatSection(context, *f, {Between("voxel_size_m", &p.voxel.voxel_size_m, 0.01, 5.0)}, {});
  }
  if (const Field* f = fields.Find("ground")) {
    perception::GroundConfig& g = p.ground;
    ReadFlatSection(context, *f,
                    {Positive("inlier_distance_m", &g.inlier_distance_m),
                     Positive("refine_distance_m", &g.refine_distance_m),
                     Between("max_normal_tilt_deg", &g.max_normal_tilt_deg, 0, 90),
                     Between("candidate_max_z_m", &g.candidate_max_z_m, -10, 10)},
                    {},
                    {{"max_iterations", &g.max_iterations, 1, 100000},
                     {"score_sample_size", &g.score_sample_size, 3, 1 << 24}});
  }
  if (const Field* f = fields.Find("dbscan")) {
    perception::DbscanConfig& d = p.dbscan;
    ReadFlatSection(context, *f, {Between("eps_m", &d.eps_m, 0.01, 10.0)}, {{"use_z", &d.use_z}},
                    {{"min_points", &d.min_points, 1, 100000},
                     {"max_grid_cells", &d.max_grid_cells, 1, 1 << 26}});
  }
  if (const Field* f = fields.Find("lshape")) {
    perception::LShapeConfig& l = p.lshape;
    ReadFlatSection(
        context, *f,
        {NonNegative("hull_band_m", &l.hull_band_m),
         Between("coarse_step_deg", &l.coarse_step_deg, 0.01, 45),
         Between("fine_step_deg", &l.fine_step_deg, 0.001, 45),
         Positive("closeness_d0_m", &l.closeness_d0_m),
         NonNegative("min_length_m", &l.min_length_m), NonNegative("min_width_m", &l.min_width_m),
         NonNegative("end_on_max_length_m", &l.end_on_max_length_m),
         Between("heading_max_z_m", &l.heading_max_z_m, -10, 10)},
        {{"use_convex_hull", &l.use_convex_hull}},
        {{"max_scored_points", &l.max_scored_points, 3, 1 << 20},
         {"heading_min_points", &l.heading_min_points, 0, 1 << 20}});
  }
  if (const Field* f = fields.Find("classifier")) {
    perception::ClassifierConfig& c = p.classifier;
    ReadFlatSection(
        context, *f,
        {NonNegative("min_length_m", &c.min_length_m),
         Positive("max_length_m", &c.max_length_m),
         Positive("max_width_m", &c.max_width_m),
         Positive("max_area_m2", &c.max_area_m2),
         Positive("max_aspect_ratio", &c.max_aspect_ratio),
         NonNegative("square_min_length_m", &c.square_min_length_m),
         Between("max_top_m", &c.max_top_m, -10, 10),
         Between("min_top_m", &c.min_top_m, -10, 10),
         Between("max_bottom_m", &c.max_bottom_m, -10, 10),
         Positive("long_min_length_m", &c.long_min_length_m),
         Positive("long_max_area_m2", &c.long_max_area_m2),
         NonNegative("long_min_width_m", &c.long_min_width_m),
         Between("long_min_top_m", &c.long_min_top_m, -10, 10),
         Between("long_max_bottom_m", &c.long_max_bottom_m, -10, 10),
         Positive("wall_min_length_m", &c.wall_min_length_m),
         NonNegative("wall_max_width_m", &c.wall_max_width_m),
         Between("wall_min_top_m", &c.wall_min_top_m, -10, 10),
         Between("occluded_max_bottom_m", &c.occluded_max_bottom_m, -10, 10),
         NonNegative("occluded_min_width_m", &c.occluded_min_width_m),
         Between("occluded_min_overlap", &c.occluded_min_overlap, 0, 1)},
        {}, {{"min_points", &c.min_points, 0, 1 << 24}, {"max_points", &c.max_points, 1, 1 << 24}});
  }
  if (const Field* f = fields.Find("tracker")) {
    perception::TrackerConfig& t = p.tracker;
    ReadFlatSection(
        context, *f,
        {Positive("gate_m", &t.gate_m), NonNegative("birth_exclusion_m", &t.birth_exclusion_m),
         Positive("position_std_m", &t.position_std_m),
         Positive("yaw_std_static_rad", &t.yaw_std_static_rad),
         Positive("yaw_std_moving_rad", &t.yaw_std_moving_rad),
         Positive("yaw_std_occluded_rad", &t.yaw_std_occluded_rad),
         Positive("max_yaw_innovation_rad", &t.max_yaw_innovation_rad),
         NonNegative("moving_speed_mps", &t.moving_speed_mps),
         Positive("init_speed_std_mps", &t.init_speed_std_mps),
         Positive("init_yaw_std_rad", &t.init_yaw_std_rad),
         Positive("init_yaw_rate_std_radps", &t.init_yaw_rate_std_radps),
         Positive("max_length_m", &t.max_length_m), Positive("max_width_m", &t.max_width_m),
         Between("size_gain_grow", &t.size_gain_grow, 0, 1),
         Between("size_gain_shrink", &t.size_gain_shrink, 0, 1),
         Positive("accel_noise_mps2", &t.ukf.accel_noise_mps2),
         Positive("yaw_accel_noise_radps2", &t.ukf.yaw_accel_noise_radps2)},
        {},
        {{"confirm_hits", &t.confirm_hits, 1, 1000},
         {"yaw_reseed_updates", &t.yaw_reseed_updates, 1, 1000},
         {"max_misses_tentative", &t.max_misses_tentative, 0, 1000},
         {"max_misses_confirmed", &t.max_misses_confirmed, 0, 1000}});
  }
}

BeamPatternKind ReadBeamPatternKind(const ReadContext& context, const Field& field) {
  const std::string name = ReadString(context, field);
  if (name == "hdl64e") return BeamPatternKind::kHdl64e;
  if (name == "uniform") return BeamPatternKind::kUniform;
  Fail(context, field, "unknown pattern '" + name + "' (allowed: hdl64e, uniform)");
}

/// The combination checks of MakeBeamPattern ("lidar.KEY = VALUE: RULE"), reported at KEY when
/// it was written (else at the `lidar` block).
void CheckBeamPattern(const ReadContext& context, const Field& lidar, const Fields& fields,
                      const LidarConfig& config) {
  try {
    MakeBeamPattern(config);
  } catch (const std::invalid_argument& e) {
    std::string message = e.what();
    const std::string prefix = "lidar.";
    const size_t equals = message.find(" = ");
    if (message.rfind(prefix, 0) == 0 && equals != std::string::npos) {
      const std::string key = message.substr(prefix.size(), equals - prefix.size());
      message = message.substr(prefix.size());
      if (const Field* f = fields.Find(key)) Fail(context, *f, message);
      Fail(context, lidar.path + "." + key, lidar.mark, message);
    }
    Fail(context, lidar, message);
  }
}

void ReadRenderViews(const ReadContext& context, const Field& field, RenderConfig& render) {
  const std::vector<std::string> allowed = {RenderViewName(RenderView::kBev),
                                            RenderViewName(RenderView::kChase)};
  const std::vector<ListItem> items = ReadStringList(context, field);
  if (items.empty()) {
    Fail(context, field, "views must list at least one view (allowed: " + JoinNames(allowed) + ")");
  }
  render.views.clear();
  for (const ListItem& item : items) {
    const RenderView view = item.value == allowed[0] ? RenderView::kBev : RenderView::kChase;
    if (item.value != allowed[0] && item.value != allowed[1]) {
      Fail(context, field.path, item.mark,
           "unknown view '" + item.value + "' (allowed: " + JoinNames(allowed) + ")");
    }
    if (std::find(render.views.begin(), render.views.end(), view) != render.views.end())
      Fail(context, field.path, item.mark, "view '" + item.value + "' is listed twice");
    render.views.push_back(view);
  }
}

void ReadRenderCameras(const ReadContext& context, const Fields& fields, RenderConfig& render) {
  if (const Field* f = fields.Find("bev")) {
    BevViewConfig& b = render.bev;
    ReadFlatSection(context, *f,
                    {{"metres_per_pixel", &b.metres_per_pixel,
                      [](double x) { return x > 0.0 && x <= 10.0; }, "must be in (0, 10]"},
                     Between("centre_ahead_m", &b.centre_ahead_m, -1000, 1000)},
                    {});
  }
  if (const Field* f = fields.Find("chase")) {
    ChaseViewConfig& c = render.chase;
    ReadFlatSection(
        context, *f,
        {Between("distance_m", &c.distance_m, 0, 200), Between("height_m", &c.height_m, 0.1, 200),
         Between("look_ahead_m", &c.look_ahead_m, 0, 200),
         Between("look_height_m", &c.look_height_m, -10, 50),
         Between("fov_deg", &c.fov_deg, 10, 150)},
        {});
    if (c.distance_m + c.look_ahead_m <= 0.0) {
      Fail(context, *f,
           "distance_m + look_ahead_m must be > 0 (the camera would look straight "
           "down its own up axis)");
    }
  }
}

}  // namespace

void ReadPerception(const ReadContext& context, const Field& field, PerceptionConfig& perception) {
  const Fields fields = ReadMap(context, field,
                                {"source", "sensing_range_m", "latency_ticks", "roi", "voxel",
                                 "ground", "dbscan", "lshape", "classifier", "tracker"});
  if (const Field* f = fields.Find("source")) {
    perception.source = ReadEnum(context, *f, kPerceptionSourceNames, "source");
  }
  if (const Field* f = fields.Find("sensing_range_m")) {
    perception.sensing_range_m = ReadDouble(context, *f);
    Require(context, *f, perception.sensing_range_m > 0.0 && perception.sensing_range_m <= 500.0,
            "must be in (0, 500]");
  }
  if (const Field* f = fields.Find("latency_ticks")) {
    perception.latency_ticks = ReadInt(context, *f);
    Require(context, *f, perception.latency_ticks >= 0 && perception.latency_ticks <= 1000,
            "must be in [0, 1000]");
  }
  ReadPipeline(context, fields, perception.pipeline);
}

void ReadLidar(const ReadContext& context, const Field& field, LidarConfig& lidar) {
  const Fields fields =
      ReadMap(context, field,
              {"pattern", "channels", "upper_fov_deg", "lower_fov_deg", "columns", "max_range_m",
               "min_range_m", "mount_x_m", "mount_y_m", "mount_z_m", "mount_yaw_rad",
               "range_stddev_m", "dropout_rate", "intensity_dropoff", "attenuation_per_m"});
  if (const Field* f = fields.Find("pattern")) lidar.pattern = ReadBeamPatternKind(context, *f);
  IntensityDropoffConfig& dropoff = lidar.intensity_dropoff;
  if (const Field* f = fields.Find("intensity_dropoff")) {
    ReadFlatSection(context, *f,
                    {Between("limit", &dropoff.limit, 0, 1),
                     Between("zero_intensity_drop", &dropoff.zero_intensity_drop, 0, 1)},
                    {{"enabled", &dropoff.enabled}});
  }
  ReadKeys(context, fields,
           {Between("upper_fov_deg", &lidar.upper_fov_deg, -90, 90),
            Between("lower_fov_deg", &lidar.lower_fov_deg, -90, 90),
            Between("max_range_m", &lidar.max_range_m, 0.1, 2000),
            NonNegative("min_range_m", &lidar.min_range_m),
            Between("mount_x_m", &lidar.mount_x_m, -20, 20),
            Between("mount_y_m", &lidar.mount_y_m, -20, 20),
            Between("mount_z_m", &lidar.mount_z_m, 0.1, 20),
            Between("mount_yaw_rad", &lidar.mount_yaw_rad, -7, 7),
            Between("range_stddev_m", &lidar.range_stddev_m, 0, 10),
            Between("dropout_rate", &lidar.dropout_rate, 0, 1),
            NonNegative("attenuation_per_m", &lidar.attenuation_per_m)},
           {}, {{"channels", &lidar.channels, 1, 512}, {"columns", &lidar.columns, 1, 36000}});
  CheckBeamPattern(context, field, fields, lidar);
}

void ReadPlanner(const ReadContext& context, const Field& field, planning::PlannerConfig& p) {
  ReadFlatSection(context, field,
                  {Positive("mu", &p.mu),
                   Positive("g_mps2", &p.g_mps2),
                   Positive("waypoint_spacing_m", &p.waypoint_spacing_m),
                   Positive("f_safe", &p.f_safe),
                   NonNegative("min_horizon_m", &p.min_horizon_m),
                   NonNegative("min_first_waypoint_gap_m", &p.min_first_waypoint_gap_m),
                   Between("resample_step_m", &p.resample_step_m, 0.05, 5.0),
                   Between("spline_eval_step_m", &p.spline_eval_step_m, 0.01, 1.0),
                   NonNegative("t_est_s", &p.t_est_s),
                   NonNegative("lateral_margin_m", &p.lateral_margin_m),
                   NonNegative("lead_min_speed_mps", &p.lead_min_speed_mps),
                   Between("same_direction_deg", &p.same_direction_deg, 0.0, 90.0),
                   NonNegative("d_buffer_m", &p.d_buffer_m),
                   Positive("v_appr_mps", &p.v_appr_mps),
                   NonNegative("w_platoon", &p.w_platoon),
                   Positive("a_max_mps2", &p.a_max_mps2),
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
  const Fields fields = ReadMap(context, field,
                                {"longitudinal", "lateral", "max_throttle", "max_brake",
                                 "emergency_brake", "max_steer", "max_steer_change"});
  if (const Field* f = fields.Find("longitudinal")) ReadGains(context, *f, c.longitudinal);
  if (const Field* f = fields.Find("lateral")) ReadGains(context, *f, c.lateral);
  const std::vector<std::pair<std::string, double*>> limits = {
      {"max_throttle", &c.max_throttle},
      {"max_brake", &c.max_brake},
      {"emergency_brake", &c.emergency_brake},
      {"max_steer", &c.max_steer},
      {"max_steer_change", &c.max_steer_change}};
  for (const auto& [key, value] : limits) {
    if (const Field* f = fields.Find(key)) {
      *value = ReadDouble(context, *f);
      Require(context, *f, *value > 0.0 && *value <= 1.0, "must be in (0, 1]");
    }
  }
}

void ReadRender(const ReadContext& context, const Field& field, RenderConfig& render) {
  const Fields fields = ReadMap(context, field,
                                {"enabled", "every", "width", "height", "views", "points",
                                 "point_size_px", "samples", "video", "overlay", "bev", "chase"});
  render.enabled = true;
  ReadKeys(context, fields, {Between("point_size_px", &render.point_size_px, 1, 32)},
           {{"enabled", &render.enabled}, {"video", &render.video}, {"overlay", &render.overlay}},
           {{"every", &render.every_ticks, 1, 1000000},
            {"width", &render.width_px, 16, 4096},
            {"height", &render.height_px, 16, 4096},
            {"samples", &render.samples, 1, 4}});
  if (const Field* f = fields.Find("samples")) {
    Require(context, *f, render.samples != 3, "must be 1, 2 or 4");
  }
  if (const Field* f = fields.Find("views")) ReadRenderViews(context, *f, render);
  if (const Field* f = fields.Find("points")) {
    const std::string points = ReadString(context, *f);
    if (points != "height" && points != "label")
      Fail(context, *f, "unknown colouring '" + points + "' (allowed: height, label)");
    render.points = points == "height" ? PointColouring::kHeight : PointColouring::kLabel;
  }
  ReadRenderCameras(context, fields, render);
}

}  // namespace jointsim::sim::detail
