// Field lists of the `perception:` section: where the planner's obstacles come from, and the
// stages of the lidar perception pipeline (perception/*.h), one sub-section each.

#include <cmath>
#include <string>

#include "sim/scenario/scenario.h"
#include "sim/scenario/schema.h"
#include "sim/scenario/yaml_reader.h"

namespace jointsim::sim::schema {
namespace {

using namespace perception;

constexpr std::array<EnumName<LShapeCriterion>, 2> kLShapeCriterionNames = {
    {{LShapeCriterion::kVariance, "variance"}, {LShapeCriterion::kCloseness, "closeness"}}};

void CheckRoi(const detail::ReadContext& context, const detail::Field& section,
              const detail::Fields&, const void* owner) {
  const auto& r = *static_cast<const RoiConfig*>(owner);
  if (r.z_min_m >= r.z_max_m) detail::Fail(context, section, "z_min_m must be below z_max_m");
}

const Schema& RoiSchema() {
  static const Schema schema = WithCheck(
      MakeSchema<RoiConfig>(
          "perception::RoiConfig",
          {Bool("circular", &RoiConfig::circular,
                "true: a disc of radius_m around the ego; false: the rectangle below"),
           Number("radius_m", &RoiConfig::radius_m, Positive(), "disc radius, m (circular only)"),
           Number("x_min_m", &RoiConfig::x_min_m, In(-500, 0), "rectangle: behind the ego, m"),
           Number("x_max_m", &RoiConfig::x_max_m, In(0, 500), "rectangle: ahead of the ego, m"),
           Number("y_half_width_m", &RoiConfig::y_half_width_m, In(0, 500),
                  "rectangle: to each side, m"),
           Number("z_min_m", &RoiConfig::z_min_m, In(-10, 10),
                  "lowest point kept (ego frame), m; below z_max_m"),
           Number("z_max_m", &RoiConfig::z_max_m, In(-10, 10), "highest point kept (ego frame), m"),
           Number("ego_half_length_m", &RoiConfig::ego_half_length_m, NonNegative(),
                  "the ego's own body cut out: half length, m"),
           Number("ego_half_width_m", &RoiConfig::ego_half_width_m, NonNegative(),
                  "the ego's own body cut out: half width, m")}),
      CheckRoi);
  return schema;
}

const Schema& VoxelSchema() {
  static const Schema schema = MakeSchema<VoxelConfig>(
      "perception::VoxelConfig",
      {Number("voxel_size_m", &VoxelConfig::voxel_size_m, In(0.01, 5.0), "voxel cube edge, m")});
  return schema;
}

const Schema& GroundSchema() {
  static const Schema schema = MakeSchema<GroundConfig>(
      "perception::GroundConfig",
      {Integer("max_iterations", &GroundConfig::max_iterations, In(1, 100000),
               "RANSAC hypotheses per frame"),
       Number("inlier_distance_m", &GroundConfig::inlier_distance_m, Positive(),
              "band around the plane counted as ground, m"),
       Number("refine_distance_m", &GroundConfig::refine_distance_m, Positive(),
              "band of the final least-squares fit, m"),
       Number("max_normal_tilt_deg", &GroundConfig::max_normal_tilt_deg, In(0, 90),
              "steeper plane hypotheses are not ground, deg"),
       Number("candidate_max_z_m", &GroundConfig::candidate_max_z_m, In(-10, 10),
              "only points this low (ego frame) are sampled, m"),
       Integer("score_sample_size", &GroundConfig::score_sample_size, In(3, 1 << 24),
               "hypotheses are scored on this many candidate points"),
       Internal("seed", &GroundConfig::seed, "the scenario's seed")});
  return schema;
}

const Schema& DbscanSchema() {
  static const Schema schema = MakeSchema<DbscanConfig>(
      "perception::DbscanConfig",
      {Number("eps_m", &DbscanConfig::eps_m, In(0.01, 10.0), "neighbourhood radius, m"),
       Integer("min_points", &DbscanConfig::min_points, In(1, 100000),
               "neighbours within eps_m (the point included) of a core point"),
       Bool("use_z", &DbscanConfig::use_z, "true: 3-D distance; false: bird's-eye view"),
       Integer("max_grid_cells", &DbscanConfig::max_grid_cells, In(1, 1 << 26),
               "grid cells at most (cells grow beyond)")});
  return schema;
}

const Schema& ClusterMergeSchema() {
  using M = ClusterMergeConfig;
  static const Schema schema = MakeSchema<M>(
      "perception::ClusterMergeConfig",
      {Bool("enabled", &M::enabled,
            "join clusters stacked one above the other (a car's body and roof split at its "
            "windows)"),
       Number("min_range_m", &M::min_range_m, NonNegative(),
              "only clusters this far from the ego (their bounding boxes' centres), m"),
       Number("max_gap_z_m", &M::max_gap_z_m, In(0, 10),
              "the upper cluster's bottom at most this far above the lower's top, m"),
       Number("max_overlap_z_m", &M::max_overlap_z_m, In(0, 10),
              "their height ranges overlap by this at most, m"),
       Number("max_lower_top_m", &M::max_lower_top_m, In(-10, 10),
              "the lower one's top at most (ego frame), m"),
       Number("max_gap_xy_m", &M::max_gap_xy_m, In(0, 10),
              "their bird's-eye bounding boxes at most this far apart, m"),
       Number("max_extent_m", &M::max_extent_m, Positive(),
              "the joined bird's-eye bounding box's diagonal at most, m")});
  return schema;
}

const Schema& MapFilterSchema() {
  using M = MapFilterConfig;
  static const Schema schema = MakeSchema<M>(
      "perception::MapFilterConfig",
      {Bool("enabled", &M::enabled,
            "drop detections whose box centre is off the map's lanes (the HD-map region of "
            "interest)"),
       Number("margin_m", &M::margin_m, In(0, 50),
              "a detection's centre may lie this far beyond a lane's edge, m"),
       Number("cell_m", &M::cell_m, InOpenClosed(0, 10), "the drivable area's bitmap cell, m")});
  return schema;
}

const Schema& LShapeSchema() {
  using L = LShapeConfig;
  static const Schema schema = MakeSchema<L>(
      "perception::LShapeConfig",
      {Choice("criterion", &L::criterion, kLShapeCriterionNames,
              "heading score of Zhang et al. 2017: closeness (Alg. 3) or variance (Alg. 4)",
              "criterion"),
       Bool("use_convex_hull", &L::use_convex_hull, "score only the points near the hull"),
       Number("heading_max_z_m", &L::heading_max_z_m, In(-10, 10),
              "the heading is searched on points at most this high (ego frame), m"),
       Number("heading_min_depth_m", &L::heading_min_depth_m, NonNegative(),
              "no points that low: the cluster's lowest this many metres are used, m"),
       Integer("heading_min_points", &L::heading_min_points, In(0, 1 << 20),
               "fewer low points than this: all points are used"),
       Number("hull_band_m", &L::hull_band_m, NonNegative(),
              "points this far inside the hull count as on it, m"),
       Number("coarse_step_deg", &L::coarse_step_deg, In(0.01, 45),
              "heading search over [0, 90) in these steps, deg"),
       Number("fine_step_deg", &L::fine_step_deg, In(0.001, 45),
              "then +- one coarse step around the best in these, deg"),
       Integer("max_scored_points", &L::max_scored_points, In(3, 1 << 20),
               "more band points are thinned by an even stride"),
       Number("closeness_d0_m", &L::closeness_d0_m, Positive(), "closeness criterion's d0, m"),
       Number("refine_band_m", &L::refine_band_m, NonNegative(),
              "band points this near an edge refine it by least squares (0: off), m"),
       Number("refine_max_step_deg", &L::refine_max_step_deg, In(0, 45),
              "the refinement turns the heading at most this far, deg"),
       Internal("sensor_xy_ego", &L::sensor_xy_ego, "lidar.mount_x_m and lidar.mount_y_m"),
       Number("min_length_m", &L::min_length_m, NonNegative(),
              "boxes are completed to at least this length, m"),
       Number("min_width_m", &L::min_width_m, NonNegative(),
              "boxes are completed to at least this width, m"),
       Number("end_on_max_length_m", &L::end_on_max_length_m, NonNegative(),
              "both sides at most this long: a vehicle seen end-on, m")});
  return schema;
}

const Schema& ClassifierSchema() {
  using C = ClassifierConfig;
  static const Schema schema = MakeSchema<C>(
      "perception::ClassifierConfig",
      {Integer("min_points", &C::min_points, In(0, 1 << 24), "fewest points of a vehicle"),
       Integer("max_points", &C::max_points, In(1, 1 << 24), "most points of a vehicle"),
       Number("min_length_m", &C::min_length_m, NonNegative(), "longer side at least, m"),
       Number("max_length_m", &C::max_length_m, Positive(), "longer side at most, m"),
       Number("max_width_m", &C::max_width_m, Positive(), "shorter side at most, m"),
       Number("max_area_m2", &C::max_area_m2, Positive(), "box area at most, m^2"),
       Number("max_aspect_ratio", &C::max_aspect_ratio, Positive(),
              "width / length at most, from square_min_length_m up"),
       Number("square_min_length_m", &C::square_min_length_m, NonNegative(),
              "length from which max_aspect_ratio applies, m"),
       Number("max_top_m", &C::max_top_m, In(-10, 10), "cluster top at most (ego z), m"),
       Number("min_top_m", &C::min_top_m, In(-10, 10), "cluster top at least (ego z), m"),
       Number("max_bottom_m", &C::max_bottom_m, In(-10, 10), "cluster bottom at most (ego z), m"),
       Number("long_min_length_m", &C::long_min_length_m, Positive(),
              "longer clusters must look like a truck, m"),
       Number("long_max_area_m2", &C::long_max_area_m2, Positive(), "truck: area at most, m^2"),
       Number("long_min_width_m", &C::long_min_width_m, NonNegative(), "truck: width at least, m"),
       Number("long_min_top_m", &C::long_min_top_m, In(-10, 10), "truck: top at least, m"),
       Number("long_max_bottom_m", &C::long_max_bottom_m, In(-10, 10), "truck: bottom at most, m"),
       Number("wall_min_length_m", &C::wall_min_length_m, Positive(),
              "wall: a thin cluster at least this long, m"),
       Number("wall_max_width_m", &C::wall_max_width_m, NonNegative(), "wall: width at most, m"),
       Number("wall_min_top_m", &C::wall_min_top_m, In(-10, 10), "wall: top at least, m"),
       Number("occluded_max_bottom_m", &C::occluded_max_bottom_m, In(-10, 10),
              "seen over a nearer vehicle: bottom at most, m"),
       Number("occluded_min_width_m", &C::occluded_min_width_m, NonNegative(),
              "seen over a nearer vehicle: width at least, m"),
       Number("occluded_min_overlap", &C::occluded_min_overlap, In(0, 1),
              "share of the azimuth span behind a nearer detection, 1"),
       Bool("occluded_by_static", &C::occluded_by_static,
            "a floating cluster may also be a vehicle whose lower part anything nearer hides "
            "(a wall, a hedge)"),
       Number("occluder_tolerance_rad", &C::occluder_tolerance_rad, In(0, 0.5),
              "... when the occluder rises to the ray below its lowest return less this, rad"),
       Internal("sensor_z_m", &C::sensor_z_m, "lidar.mount_z_m"),
       Number("occluded_setback_m", &C::occluded_setback_m, In(0, 10),
              "seen over a nearer vehicle: the box starts at most this much nearer than the "
              "seen part, m"),
       Number("range_slack_per_m", &C::range_slack_per_m, In(0, 0.1),
              "height rules relaxed by this per metre of range (the beam spacing), m/m"),
       Number("range_slack_from_m", &C::range_slack_from_m, NonNegative(),
              "... beyond this range from the ego, m"),
       Number("range_slack_min_width_m", &C::range_slack_min_width_m, NonNegative(),
              "... for clusters at least this deep (shorter side), m"),
       Number("range_slack_min_height_m", &C::range_slack_min_height_m, NonNegative(),
              "... and this tall when the slack is what keeps them, m")});
  return schema;
}

const Schema& MotionNoiseSchema() {
  using M = MotionNoiseConfig;
  static const Schema schema =
      MakeSchema<M>("perception::MotionNoiseConfig",
                    {Number("cv_accel_noise_mps2", &M::cv_accel_noise_mps2, Positive(),
                            "CV model: std of the white acceleration, m/s^2"),
                     Number("cv_yaw_rate_noise_radps", &M::cv_yaw_rate_noise_radps, Positive(),
                            "CV and CA models: std of the white yaw rate, rad/s"),
                     Number("ctrv_accel_noise_mps2", &M::ctrv_accel_noise_mps2, Positive(),
                            "CTRV model: std of the white acceleration, m/s^2"),
                     Number("ctrv_yaw_accel_noise_radps2", &M::ctrv_yaw_accel_noise_radps2,
                            Positive(), "CTRV model: std of the white yaw acceleration, rad/s^2"),
                     Number("ca_jerk_noise_mps3", &M::ca_jerk_noise_mps3, Positive(),
                            "CA model: std of the white jerk, m/s^3")});
  return schema;
}

// Each row of the IMM's transition matrix is a distribution: its switching probabilities
// leave a non-negative probability of staying.
void CheckTransitionRows(const detail::ReadContext& context, const detail::Field& section,
                         const detail::Fields& fields, const void* owner) {
  const ModeMatrix p = static_cast<const ModeTransitionConfig*>(owner)->Matrix();
  for (int i = 0; i < kMotionModelCount; ++i) {
    const double switching = p.row(i).sum() - p(i, i);
    if (switching <= 1.0) continue;
    const std::string from(kMotionModelNames[static_cast<size_t>(i)]);
    const detail::Field* written = nullptr;
    for (const std::string_view to : kMotionModelNames) {
      const detail::Field* f = fields.Find(from + "_to_" + std::string(to));
      if (f != nullptr) written = f;
    }
    const std::string message = "the switching probabilities from " + from +
                                " must sum to at most 1, got " + detail::FormatNumber(switching);
    if (written != nullptr) detail::Fail(context, *written, message);
    detail::Fail(context, section, message);
  }
}

const Schema& ModeTransitionSchema() {
  using T = ModeTransitionConfig;
  static const Schema schema = WithCheck(
      MakeSchema<T>(
          "perception::ModeTransitionConfig",
          {Number("cv_to_ctrv", &T::cv_to_ctrv, In(0, 1),
                  "P(CTRV now | CV one frame ago), per frame; P(CV | CV) is the rest of the row"),
           Number("cv_to_ca", &T::cv_to_ca, In(0, 1), "P(CA | CV), per frame"),
           Number("ctrv_to_cv", &T::ctrv_to_cv, In(0, 1), "P(CV | CTRV), per frame"),
           Number("ctrv_to_ca", &T::ctrv_to_ca, In(0, 1), "P(CA | CTRV), per frame"),
           Number("ca_to_cv", &T::ca_to_cv, In(0, 1), "P(CV | CA), per frame"),
           Number("ca_to_ctrv", &T::ca_to_ctrv, In(0, 1), "P(CTRV | CA), per frame")}),
      CheckTransitionRows);
  return schema;
}

const Schema& ImmSchema() {
  using I = ImmConfig;
  static const Schema schema =
      MakeSchema<I>("perception::ImmConfig",
                    {Inline("noise", &I::noise, MotionNoiseSchema()),
                     Section("transition", &I::transition, ModeTransitionSchema(),
                             "Markov model switching: P(model now | model one frame ago)")});
  return schema;
}

const Schema& RegistrationSchema() {
  using R = RegistrationConfig;
  static const Schema schema = MakeSchema<R>(
      "perception::RegistrationConfig",
      {Bool("enabled", &R::enabled,
            "a track's speed measured from its cluster's outline in consecutive frames"),
       Number("bottom_m", &R::bottom_m, NonNegative(),
              "the outline: points this far above the ground at least, m"),
       Number("top_m", &R::top_m, Positive(), "and this far at most, m"),
       Number("normal_radius_m", &R::normal_radius_m, Positive(),
              "neighbours for an outline point's normal, m"),
       Number("min_linearity", &R::min_linearity, In(0, 1),
              "an outline point's neighbours lie on a line at least this well, 1"),
       Number("max_pair_m", &R::max_pair_m, Positive(), "registration pairs at most this far, m"),
       Number("max_residual_m", &R::max_residual_m, Positive(),
              "and at most this far from the line, m"),
       Integer("iterations", &R::iterations, In(1, 100), "registration iterations at most"),
       Number("prior_weight", &R::prior_weight, NonNegative(),
              "weight of the predicted displacement, in pairs"),
       Integer("min_pairs", &R::min_pairs, In(1, 100000), "fewer pairs: no measurement"),
       Number("point_std_m", &R::point_std_m, Positive(),
              "registration error along a fully measured direction, m"),
       Number("min_information", &R::min_information, In(0, 1),
              "share of the pairs measuring the heading's direction, at least"),
       Number("gate_sigma", &R::gate_sigma, Positive(),
              "a measured speed further than this many innovation stds is not used")});
  return schema;
}

const Schema& TrackerSchema() {
  using T = TrackerConfig;
  static const Schema schema = MakeSchema<T>(
      "perception::TrackerConfig",
      {Internal("ego_lever_arm_m", &T::ego_lever_arm_m,
                "half the ego model's wheelbase (planner driver), else 0"),
       Internal("sensor_xy_ego", &T::sensor_xy_ego, "lidar.mount_x_m and lidar.mount_y_m"),
       Section("imm", &T::imm, ImmSchema(), "IMM filter: CV, CTRV and CA models (EKF each)"),
       Number("gate_chi2", &T::gate_chi2, Positive(),
              "gate on the squared Mahalanobis distance of the centre innovation (2 dof), 1"),
       Number("gate_m", &T::gate_m, Positive(), "and never a centre further than this, m"),
       Integer("confirm_hits", &T::confirm_hits, In(1, 1000),
               "hits before a tentative track is confirmed (goes to the planner)"),
       Integer("max_misses_tentative", &T::max_misses_tentative, In(0, 1000),
               "misses in a row a tentative track survives"),
       Integer("max_misses_confirmed", &T::max_misses_confirmed, In(0, 1000),
               "misses in a row a confirmed track survives coasting"),
       Integer("coast_output_misses", &T::coast_output_misses, In(0, 1000),
               "a coasting track goes to the planner for this many misses at most"),
       Number("birth_exclusion_m", &T::birth_exclusion_m, NonNegative(),
              "no new track this close to an existing one, m"),
       Bool("exclude_fragments", &T::exclude_fragments,
            "no new track from a detection centred in the box of a track updated this tick"),
       Integer("reclaim_misses", &T::reclaim_misses, In(1, 1000),
               "a detection outside every gate restarts a confirmed track within "
               "birth_exclusion_m unseen this long (same id)"),
       Number("position_std_m", &T::position_std_m, Positive(), "measured box centre std, m"),
       Number("whole_position_std_m", &T::whole_position_std_m, Positive(),
              "... of a box whose length shows whole (no end hidden, as long as the track), m"),
       Number("whole_length_tolerance_m", &T::whole_length_tolerance_m, NonNegative(),
              "... within this of the track's length, m"),
       Number("yaw_std_static_rad", &T::yaw_std_static_rad, Positive(),
              "box yaw std of a static track, rad"),
       Number("yaw_std_moving_rad", &T::yaw_std_moving_rad, Positive(),
              "box yaw std of a moving track, rad"),
       Number("yaw_std_occluded_rad", &T::yaw_std_occluded_rad, Positive(),
              "box yaw std of a vehicle seen over another, rad"),
       Number("max_yaw_innovation_rad", &T::max_yaw_innovation_rad, Positive(),
              "box yaw further off (mod pi) is not used, rad"),
       Integer("yaw_reseed_updates", &T::yaw_reseed_updates, In(1, 1000),
               "... unless this many updates in a row say so: the heading restarts"),
       Number("reseed_min_length_m", &T::reseed_min_length_m, NonNegative(),
              "only boxes of clusters this long reseed the heading, m"),
       Number("cut_reseed_min_length_m", &T::cut_reseed_min_length_m, NonNegative(),
              "... or this long when an end is hidden behind something nearer, m"),
       Number("moving_speed_mps", &T::moving_speed_mps, NonNegative(),
              "faster tracks are moving, m/s"),
       Number("flip_speed_mps", &T::flip_speed_mps, NonNegative(),
              "a track this fast backwards (and by twice its std) turns around, m/s"),
       Integer("settled_heading_updates", &T::settled_heading_updates, In(1, 100000),
               "updates moving forwards after which a track's heading is settled"),
       Number("settled_flip_speed_mps", &T::settled_flip_speed_mps, NonNegative(),
              "a settled track turns around only this fast backwards, m/s"),
       Integer("unturn_forward_updates", &T::unturn_forward_updates, In(1, 100000),
               "updates moving forwards after which a short end-on-turned box is taken along "
               "the track's axes"),
       Integer("motion_window_updates", &T::motion_window_updates, In(2, 100000),
               "updates over which a track's measured motion is compared with its axis"),
       Number("motion_reseed_speed_mps", &T::motion_reseed_speed_mps, Positive(),
              "motion this fast ..., m/s"),
       Number("motion_reseed_angle_rad", &T::motion_reseed_angle_rad, In(0, 1.5708),
              "... this far off the track's axis (mod pi) restarts its heading along it, rad"),
       Number("init_speed_std_mps", &T::init_speed_std_mps, Positive(), "speed std at birth, m/s"),
       Number("reclaim_speed_std_mps", &T::reclaim_speed_std_mps, Positive(),
              "speed std of a reclaimed track, at least (its coasting filter's if larger, "
              "init_speed_std_mps at most), m/s"),
       Number("init_yaw_std_rad", &T::init_yaw_std_rad, Positive(), "yaw std at birth, rad"),
       Number("init_yaw_rate_std_radps", &T::init_yaw_rate_std_radps, Positive(),
              "yaw rate std at birth, rad/s"),
       Number("init_accel_std_mps2", &T::init_accel_std_mps2, Positive(),
              "acceleration std at birth, m/s^2"),
       Number("max_length_m", &T::max_length_m, Positive(), "track length at most, m"),
       Number("max_width_m", &T::max_width_m, Positive(), "track width at most, m"),
       Number("size_gain_grow", &T::size_gain_grow, In(0, 1),
              "gain toward a larger measured extent, 1"),
       Number("size_gain_shrink", &T::size_gain_shrink, In(0, 1),
              "gain toward a smaller measured extent, 1"),
       Section("registration", &T::registration, RegistrationSchema(),
               "a track's speed from its outline's shift between frames")});
  return schema;
}

const Schema& SilhouetteSchema() {
  using S = SilhouetteConfig;
  static const Schema schema = MakeSchema<S>(
      "perception::SilhouetteConfig",
      {Bool("enabled", &S::enabled,
            "find the ends of each detection that a nearer object hides: its box is completed "
            "from the other end"),
       Number("window_rad", &S::window_rad, In(0, 0.2),
              "an occluder lies within this azimuth beyond the end, rad"),
       Number("nearer_m", &S::nearer_m, Positive(),
              "... at least this much nearer than the end's corner, m"),
       Number("body_height_m", &S::body_height_m, In(-10, 10),
              "... and rises to the ray to this height over the ground at the corner, m"),
       Number("tolerance_rad", &S::tolerance_rad, In(0, 0.5), "... less this, rad")});
  return schema;
}

const Schema& DeskewTracksSchema() {
  using D = ObjectDeskewConfig;
  static const Schema schema = MakeSchema<D>(
      "perception::ObjectDeskewConfig",
      {Bool("enabled", &D::enabled,
            "move each point of a confirmed track faster than min_speed_mps by the track's "
            "velocity over the point's age (to where the car is at the revolution's end)"),
       Number("margin_m", &D::margin_m, In(0, 5),
              "a point is the track's when, so moved, it falls within the track's box grown by "
              "this (the track's box it lies deepest in, when several), m"),
       Number("min_speed_mps", &D::min_speed_mps, NonNegative(),
              "tracks faster than this are moved (a vehicle pulling away from rest), m/s")});
  return schema;
}

const Schema& WeatherFilterSchema() {
  using W = WeatherFilterConfig;
  static const Schema schema = MakeSchema<W>(
      "perception::WeatherFilterConfig",
      {Bool("enabled", &W::enabled,
            "remove weather false returns: near, dim and isolated points (DROR + intensity)"),
       Number("max_range_m", &W::max_range_m, In(0, 200),
              "only points nearer than this (horizontal, from the lidar) are tested, m"),
       Number("max_intensity", &W::max_intensity, In(0, 1.01),
              "candidates are dimmer than this (intensity / 255; above 1: every point), 1"),
       Number("radius_multiplier", &W::radius_multiplier, Positive(),
              "DROR: search radius = multiplier x range x azimuth step, 1"),
       Number("min_radius_m", &W::min_radius_m, Positive(), "DROR: smallest search radius, m"),
       Integer("min_neighbours", &W::min_neighbours, In(1, 1000),
               "DROR: a point with fewer other points within its radius is an outlier"),
       Bool("require_bright_neighbour", &W::require_bright_neighbour,
            "an outlier also when none of its neighbours is brighter than max_intensity"),
       Internal("azimuth_step_rad", &W::azimuth_step_rad, "2 pi / lidar.columns"),
       Internal("sensor_xy_ego", &W::sensor_xy_ego, "lidar.mount_x_m and lidar.mount_y_m")});
  return schema;
}

const Schema& PipelineSchema() {
  using P = PipelineConfig;
  static const Schema schema = MakeSchema<P>(
      "perception::PipelineConfig",
      {Section("weather_filter", &P::weather_filter, WeatherFilterSchema(),
               "stage 0: weather false returns removed before the region of interest"),
       Bool("deskew", &P::deskew,
            "move every lidar point into the ego frame at the revolution's end with the ego's "
            "speed and yaw rate (moving vehicles stay skewed)"),
       Section("deskew_tracks", &P::deskew_tracks, DeskewTracksSchema(),
               "with deskew: the points of moving tracks moved by the track's velocity"),
       Section("roi", &P::roi, RoiSchema(), "region of interest around the ego"),
       Section("voxel", &P::voxel, VoxelSchema(), "voxel down-sampling"),
       Section("ground", &P::ground, GroundSchema(), "RANSAC ground removal"),
       Section("dbscan", &P::dbscan, DbscanSchema(), "DBSCAN clustering"),
       Section("cluster_merge", &P::cluster_merge, ClusterMergeSchema(),
               "stacked clusters joined into one"),
       Section("lshape", &P::lshape, LShapeSchema(), "L-shape box fitting"),
       Section("classifier", &P::classifier, ClassifierSchema(), "rule-based classifier"),
       Section("map_filter", &P::map_filter, MapFilterSchema(),
               "detections off the road dropped by the map"),
       Section("silhouette", &P::silhouette, SilhouetteSchema(),
               "the ends of each detection hidden behind something nearer"),
       Section("tracker", &P::tracker, TrackerSchema(), "IMM tracking by detection")});
  return schema;
}

}  // namespace

const Schema& PerceptionSchema() {
  using P = PerceptionConfig;
  static const Schema schema = MakeSchema<P>(
      "PerceptionConfig",
      {Choice("source", &P::source, kPerceptionSourceNames,
              "the planner's obstacles: ground truth, or lidar perception's confirmed tracks",
              "source"),
       Number("sensing_range_m", &P::sensing_range_m, InOpenClosed(0, 500),
              "ground truth: vehicles whose centre is this close, m"),
       Integer(
           "latency_ticks", &P::latency_ticks, In(0, 1000),
           "lidar: the planner gets the perception output of this many ticks earlier (from 1, on "
           "2+ threads, a scan's perception runs beside the next scan: same results, faster)"),
       Inline("pipeline", &P::pipeline, PipelineSchema())});
  return schema;
}

}  // namespace jointsim::sim::schema
