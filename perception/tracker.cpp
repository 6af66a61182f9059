#include "perception/tracker.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/pose2.h"
#include "perception/ego_motion.h"
#include "perception/silhouette.h"

namespace jointsim::perception {

namespace {

constexpr double kForbidden = 1e9;

// The representative of yaw_rad + k pi nearest to reference_rad (box yaw has period pi).
double AlignYaw(double yaw_rad, double reference_rad) {
  double d = core::WrapAngle(yaw_rad - reference_rad);
  if (d > 0.5 * core::kPi) d -= core::kPi;
  if (d <= -0.5 * core::kPi) d += core::kPi;
  return reference_rad + d;
}

}  // namespace

void Tracker::Reset() {
  tracks_.clear();
  next_id_ = 0;
  has_previous_ego_ = false;
}

Eigen::Vector2d Tracker::MeasuredCentre(const Track& track, const BoxFit& detection,
                                        bool* axes_agree) const {
  const double yaw = AlignYaw(detection.box.yaw_rad, track.x()(kYaw));
  const bool agree = std::abs(yaw - track.x()(kYaw)) <= config_.max_yaw_innovation_rad;
  if (axes_agree != nullptr) *axes_agree = agree;
  if (detection.occluded) return detection.box.centre;
  // One end hidden behind something nearer (silhouette.h): the box is completed from the end
  // seen whole, in the track's axes when the box's are turned (a car's end reappearing from
  // behind a van is a short box across it).
  const bool cut = detection.cut_right != detection.cut_left;
  // Turned axes: a standing vehicle's end seen across it; a moving one's box across its motion
  // is more likely another vehicle's (crossing traffic), so its centre is left as fitted.
  const bool moving = std::abs(track.x()(kSpeed)) > config_.moving_speed_mps;
  if (!agree && (!cut || moving)) return detection.box.centre;
  const core::OrientedBox box =
      agree ? detection.box : BoundsAlong(detection.observed, track.x()(kYaw));
  // Partly seen vehicles: the seen corner is right, the far sides come from the track's size.
  const core::OrientedBox completed =
      AnchorBoxAtCorner(box, detection.seen_corner, std::max(track.length_m, box.length_m),
                        std::max(track.width_m, box.width_m), Eigen::Vector2d::Zero());
  if (!cut) return completed.centre;
  // Which end is whole is a guess (the occluder may end where the vehicle does): of the two
  // completions, the one the prediction agrees with.
  const Eigen::Vector2d from_whole =
      CompleteFromWholeEnd(completed, detection.observed, detection.cut_left, config_.sensor_xy_ego)
          .centre;
  const Eigen::Vector2d predicted = track.x().head<2>();
  return (from_whole - predicted).squaredNorm() < (completed.centre - predicted).squaredNorm()
             ? from_whole
             : completed.centre;
}

bool Tracker::ShowsWholeLength(const Track& track, const BoxFit& detection, bool axes_agree) const {
  // A box the L-shape completed to its minimum length moves as the seen corner changes ends.
  constexpr double kCompletedM = 0.05;
  return axes_agree && !detection.occluded && !detection.cut_left && !detection.cut_right &&
         detection.box.length_m <= detection.observed.length_m + kCompletedM &&
         std::abs(detection.observed.length_m - track.length_m) <= config_.whole_length_tolerance_m;
}

void Tracker::Initialise(Track& track, const Eigen::Vector2d& centre, double yaw_rad,
                         double speed_mps, double speed_std_mps) const {
  if (speed_std_mps <= 0.0) speed_std_mps = config_.init_speed_std_mps;
  GaussianState state;
  state.x << centre.x(), centre.y(), core::WrapAngle(yaw_rad), speed_mps, 0.0, 0.0;
  state.P = MotionCovariance::Zero();
  state.P.diagonal() << config_.position_std_m * config_.position_std_m,
      config_.position_std_m * config_.position_std_m,
      config_.init_yaw_std_rad * config_.init_yaw_std_rad, speed_std_mps * speed_std_mps,
      config_.init_yaw_rate_std_radps * config_.init_yaw_rate_std_radps,
      config_.init_accel_std_mps2 * config_.init_accel_std_mps2;
  ImmInitialise(state, track.filter);
}

PoseMeasurement Tracker::Measurement(const Track& track, const Eigen::Vector2d& centre,
                                     const BoxFit& detection, bool axes_agree) const {
  const bool moving = std::abs(track.x()(kSpeed)) > config_.moving_speed_mps;
  PoseMeasurement z;
  z.position_m = centre;
  // Box symmetry: the box's yaw is known modulo pi, so the representative nearest the track's.
  z.yaw_rad = AlignYaw(detection.box.yaw_rad, track.x()(kYaw));
  z.use_yaw = axes_agree;
  // A box whose length shows whole measures its centre from both ends: no far side comes from
  // the track's size.
  z.position_std_m = ShowsWholeLength(track, detection, axes_agree) ? config_.whole_position_std_m
                                                                    : config_.position_std_m;
  z.yaw_std_rad = detection.occluded ? config_.yaw_std_occluded_rad
                  : moving           ? config_.yaw_std_moving_rad
                                     : config_.yaw_std_static_rad;
  return z;
}

const BoxFit& Tracker::Unturned(const Track& track, const BoxFit& detection,
                                BoxFit& scratch) const {
  if (track.forward_updates < config_.unturn_forward_updates || detection.occluded)
    return detection;
  const double heading = track.x()(kYaw);
  const auto off = [heading](double yaw) { return std::abs(AlignYaw(yaw, heading) - heading); };
  const double turn = std::abs(AlignYaw(detection.box.yaw_rad, detection.observed.yaw_rad) -
                               detection.observed.yaw_rad);
  if (turn < 0.25 * core::kPi || off(detection.box.yaw_rad) <= config_.max_yaw_innovation_rad ||
      off(detection.observed.yaw_rad) > config_.max_yaw_innovation_rad) {
    return detection;
  }
  scratch = detection;
  scratch.box = AnchorBoxAtCorner(detection.observed, detection.seen_corner,
                                  std::max(detection.observed.length_m, track.length_m),
                                  std::max(detection.observed.width_m, track.width_m),
                                  Eigen::Vector2d::Zero());
  return scratch;
}

double Tracker::AssociationCost(const Track& track, const BoxFit& seen) const {
  BoxFit scratch;
  const BoxFit& detection = Unturned(track, seen, scratch);
  const Eigen::Vector2d centre = MeasuredCentre(track, detection, nullptr);
  const Eigen::Vector2d predicted(track.x()(kX), track.x()(kY));
  if ((centre - predicted).norm() > config_.gate_m) return kForbidden;
  PoseMeasurement z;
  z.position_m = centre;
  z.position_std_m = config_.position_std_m;
  const Innovation innovation = PoseInnovation(track.filter.combined, z);
  const double d2 = innovation.MahalanobisSquared();
  if (d2 > config_.gate_chi2) return kForbidden;
  // The negative log-likelihood (up to a constant): an uncertain (coasting) track pays for its
  // wide gate, so it does not take a detection a well-predicted one explains.
  return d2 + std::log(innovation.S.topLeftCorner<2, 2>().determinant());
}

void Tracker::ReseedHeading(Track& track, const BoxFit& detection) const {
  // The state restarts as at birth, at the measured box (keeping id and confirmation): the old
  // motion was estimated along the wrong axis, and a centre that jumps with the new size and
  // heading must not read as speed.
  const double yaw = AlignYaw(detection.box.yaw_rad, track.x()(kYaw));
  track.length_m = std::min(detection.box.length_m, config_.max_length_m);
  track.width_m = std::min(detection.box.width_m, config_.max_width_m);
  Initialise(track, MeasuredCentre(track, detection, nullptr), yaw);
  track.yaw_disagreements = 0;
  track.forward_updates = 0;
}

void Tracker::FollowMotion(Track& track, const Eigen::Vector2d& centre, double dt_s) const {
  const bool first = track.motion_anchor_age < 0;
  if (!first && ++track.motion_anchor_updates < config_.motion_window_updates) return;
  const Eigen::Vector2d moved = centre - track.motion_anchor;
  const double elapsed_s = (track.age - track.motion_anchor_age) * dt_s;
  track.motion_anchor = centre;  // the next window starts here
  track.motion_anchor_age = track.age;
  track.motion_anchor_updates = 0;
  if (first) return;
  const double speed = moved.norm() / elapsed_s;
  if (speed <= config_.motion_reseed_speed_mps) return;
  const double heading = std::atan2(moved.y(), moved.x());
  const double off = std::abs(AlignYaw(heading, track.x()(kYaw)) - track.x()(kYaw));
  if (off <= config_.motion_reseed_angle_rad) return;
  Initialise(track, centre, heading, speed);
  track.yaw_disagreements = 0;
  track.forward_updates = 0;
}

double Tracker::FlipSpeed(const Track& track) const {
  return track.forward_updates >= config_.settled_heading_updates ? config_.settled_flip_speed_mps
                                                                  : config_.flip_speed_mps;
}

void Tracker::KeepOutline(Track& track, const BoxFit& detection, const Outline* outline) {
  track.outline.clear();
  if (outline == nullptr || detection.occluded) return;
  track.outline = outline->points;
  track.outline_centre = track.x().head<2>();
}

void Tracker::UpdateSpeed(Track& track, const Outline& outline, double dt_s) {
  const RegistrationConfig& rc = config_.registration;
  const MotionState& x = track.x();
  // The last outline turned by the yaw change the filter predicts, about the track's centre
  // then; the translation from there is predicted along the heading.
  const Eigen::Rotation2Dd turn(x(kYawRate) * dt_s);
  turned_.resize(track.outline.size());
  for (size_t i = 0; i < track.outline.size(); ++i)
    turned_[i] = track.outline_centre + turn * (track.outline[i] - track.outline_centre);
  const Eigen::Vector2d heading(std::cos(x(kYaw)), std::sin(x(kYaw)));
  const Registration registration =
      RegisterOutlines(turned_, outline, x(kSpeed) * dt_s * heading, rc, registration_ws_);
  if (!registration.ok) return;
  const double information = registration.Information(heading);
  if (information < rc.min_information) return;
  const double speed = registration.translation.dot(heading) / dt_s;
  const double std_mps = rc.point_std_m / (dt_s * std::sqrt(information));
  const double innovation_std = std::sqrt(SpeedInnovationVariance(track.filter.combined, std_mps));
  if (std::abs(speed - x(kSpeed)) > rc.gate_sigma * innovation_std) return;
  ImmUpdateSpeed(speed, std_mps, track.filter);
}

void Tracker::UpdateTrack(Track& track, const BoxFit& seen, const Outline* outline, double dt_s) {
  BoxFit scratch;
  const BoxFit& detection = Unturned(track, seen, scratch);
  bool axes_agree = false;
  MeasuredCentre(track, detection, &axes_agree);
  // Only boxes with a face or side of some length tell the heading (small pieces do not).
  // A box with a hidden end may be the vehicle's end seen across it.
  const bool informative = !detection.occluded &&
                           detection.observed.length_m >= (detection.cut_right || detection.cut_left
                                                               ? config_.cut_reseed_min_length_m
                                                               : config_.reseed_min_length_m);
  if (axes_agree) {
    track.yaw_disagreements = 0;
  } else if (informative) {
    ++track.yaw_disagreements;
  }
  if (track.yaw_disagreements >= config_.yaw_reseed_updates) ReseedHeading(track, detection);
  const Eigen::Vector2d centre = MeasuredCentre(track, detection, &axes_agree);
  ImmUpdatePose(Measurement(track, centre, detection, axes_agree), track.filter);
  if (config_.registration.enabled && outline != nullptr && !detection.occluded &&
      !track.outline.empty()) {
    UpdateSpeed(track, *outline, dt_s);
  }
  KeepOutline(track, detection, outline);
  FollowMotion(track, centre, dt_s);
  // Moving tracks: the heading follows the velocity (never drive backwards at speed).
  const double speed_std = std::sqrt(track.filter.combined.P(kSpeed, kSpeed));
  if (track.x()(kSpeed) < -std::max(FlipSpeed(track), 2.0 * speed_std)) {
    ImmFlipHeading(track.filter);
    track.forward_updates = 0;
  } else if (track.x()(kSpeed) > config_.moving_speed_mps) {
    ++track.forward_updates;
  }
  // Size: a robust upper envelope of the extents seen (a partial view only ever shows less
  // than the car; a one-off merge with a neighbour should not stick).
  if (axes_agree) {
    const auto envelope = [this](double current, double seen, double max_m) {
      if (seen > max_m) return current;
      const double gain = seen > current ? config_.size_gain_grow : config_.size_gain_shrink;
      return current + gain * (seen - current);
    };
    track.length_m = envelope(track.length_m, detection.box.length_m, config_.max_length_m);
    track.width_m = envelope(track.width_m, detection.box.width_m, config_.max_width_m);
  }
  ++track.hits;
  track.misses = 0;
  track.updated = true;
  if (track.hits >= config_.confirm_hits) track.state = TrackState::kConfirmed;
}

void Tracker::Reclaim(Track& track, const BoxFit& detection, const Outline* outline) const {
  const MotionState before = track.x();
  const double speed_std = std::min(
      config_.init_speed_std_mps,
      std::max(config_.reclaim_speed_std_mps, std::sqrt(track.filter.combined.P(kSpeed, kSpeed))));
  // The place and heading restart at the box (its yaw aligned with the track's); the speed is
  // kept as the prior mean, as uncertain as the coasting filter says but at least
  // reclaim_speed_std_mps: a vehicle hidden for a few frames keeps its pace. (Keeping the
  // track's heading instead was measured worse: seed 7's Dyn. R=20 E_v 0.10 -> 0.31 m/s.)
  Initialise(track, MeasuredCentre(track, detection, nullptr),
             AlignYaw(detection.box.yaw_rad, before(kYaw)), before(kSpeed), speed_std);
  track.yaw_disagreements = 0;
  ++track.hits;
  track.misses = 0;
  track.updated = true;
  track.state = TrackState::kConfirmed;
  KeepOutline(track, detection, outline);
}

void Tracker::Birth(const BoxFit& detection, const Outline* outline) {
  // The nearest unseen confirmed track within the exclusion radius takes the detection; any
  // other track there forbids a birth.
  Track* unseen = nullptr;
  double unseen_distance = config_.birth_exclusion_m;
  bool excluded = false;
  for (Track& t : tracks_) {
    const double d = (t.x().head<2>() - detection.box.centre).norm();
    if (d >= config_.birth_exclusion_m) continue;
    excluded = true;
    if (t.confirmed() && t.misses >= config_.reclaim_misses && d < unseen_distance) {
      unseen = &t;
      unseen_distance = d;
    }
  }
  if (unseen != nullptr) {
    Reclaim(*unseen, detection, outline);
    return;
  }
  if (excluded) return;
  if (config_.exclude_fragments) {
    for (const Track& t : tracks_) {
      const core::OrientedBox box{t.x().head<2>(), t.x()(kYaw), t.length_m, t.width_m};
      if (t.confirmed() && t.updated && box.Contains(detection.observed.centre)) return;
    }
  }
  Track track;
  track.id = next_id_++;
  Initialise(track, detection.box.centre, detection.box.yaw_rad);
  track.length_m = std::min(detection.box.length_m, config_.max_length_m);
  track.width_m = std::min(detection.box.width_m, config_.max_width_m);
  track.hits = 1;
  track.updated = true;
  track.state =
      track.hits >= config_.confirm_hits ? TrackState::kConfirmed : TrackState::kTentative;
  KeepOutline(track, detection, outline);
  tracks_.push_back(track);
}

core::Pose2 Tracker::CurrentFromPrevious(double ego_speed_mps, double ego_yaw_rate_radps,
                                         double dt_s) const {
  // The ego's arc uses the mean of the previous and current speed and yaw rate (trapezoidal
  // over dt).
  const double v = has_previous_ego_ ? 0.5 * (previous_speed_mps_ + ego_speed_mps) : ego_speed_mps;
  const double w = has_previous_ego_ ? 0.5 * (previous_yaw_rate_radps_ + ego_yaw_rate_radps)
                                     : ego_yaw_rate_radps;
  return EgoIncrement(v, w, dt_s, config_.ego_lever_arm_m).inverse();
}

std::vector<TrackMotion> Tracker::PredictMoving(double ego_speed_mps, double ego_yaw_rate_radps,
                                                double dt_s, double min_speed_mps) const {
  std::vector<TrackMotion> moving;
  const core::Pose2 T_curr_prev = CurrentFromPrevious(ego_speed_mps, ego_yaw_rate_radps, dt_s);
  for (const Track& track : tracks_) {
    if (!track.confirmed() || std::abs(track.x()(kSpeed)) <= min_speed_mps) continue;
    ImmFilter predicted = track.filter;
    ImmPredict(config_.imm, dt_s, predicted);
    TransformFilter(T_curr_prev, predicted);
    const MotionState& x = predicted.combined.x;
    TrackMotion& m = moving.emplace_back();
    m.box.centre = {x(kX), x(kY)};
    m.box.yaw_rad = x(kYaw);
    m.box.length_m = track.length_m;
    m.box.width_m = track.width_m;
    m.velocity_mps = x(kSpeed) * m.box.axis();
    m.yaw_rate_radps = x(kYawRate);
  }
  return moving;
}

core::Obstacles Tracker::Update(const std::vector<BoxFit>& detections, double ego_speed_mps,
                                double ego_yaw_rate_radps, double dt_s,
                                std::span<const Outline> outlines) {
  if (!outlines.empty() && outlines.size() != detections.size()) {
    throw std::invalid_argument("Tracker::Update: " + std::to_string(outlines.size()) +
                                " outlines for " + std::to_string(detections.size()) +
                                " detections");
  }
  const auto outline_of = [&](int j) {
    return outlines.empty() ? nullptr : &outlines[static_cast<size_t>(j)];
  };
  // 1. Predict in the previous ego frame, then move into the current one.
  const core::Pose2 T_curr_prev = CurrentFromPrevious(ego_speed_mps, ego_yaw_rate_radps, dt_s);
  for (Track& track : tracks_) {
    ImmPredict(config_.imm, dt_s, track.filter);
    TransformFilter(T_curr_prev, track.filter);
    track.motion_anchor = T_curr_prev * track.motion_anchor;
    for (Eigen::Vector2d& p : track.outline) p = T_curr_prev * p;
    track.outline_centre = T_curr_prev * track.outline_centre;
    track.updated = false;
    ++track.age;
  }
  has_previous_ego_ = true;
  previous_speed_mps_ = ego_speed_mps;
  previous_yaw_rate_radps_ = ego_yaw_rate_radps;

  // 2. Global nearest neighbour: Hungarian assignment on the gated cost.
  const int rows = static_cast<int>(tracks_.size()), cols = static_cast<int>(detections.size());
  cost_.assign(static_cast<size_t>(rows) * static_cast<size_t>(cols), kForbidden);
  for (int i = 0; i < rows; ++i) {
    const Track& track = tracks_[static_cast<size_t>(i)];
    const Eigen::Vector2d predicted(track.x()(kX), track.x()(kY));
    for (int j = 0; j < cols; ++j) {
      const BoxFit& detection = detections[static_cast<size_t>(j)];
      if ((detection.box.centre - predicted).norm() > config_.gate_m + config_.max_length_m) {
        continue;  // cheap pre-gate before anchoring
      }
      const double cost = AssociationCost(track, detection);
      if (cost < kForbidden) cost_[static_cast<size_t>(i * cols + j)] = cost;
    }
  }
  SolveAssignment(cost_, rows, cols, kForbidden, hungarian_, track_to_detection_);

  // 3. Updates, misses, deletions, births.
  detection_used_.assign(static_cast<size_t>(cols), 0);
  for (int i = 0; i < rows; ++i) {
    const int j = track_to_detection_[static_cast<size_t>(i)];
    Track& track = tracks_[static_cast<size_t>(i)];
    if (j >= 0) {
      UpdateTrack(track, detections[static_cast<size_t>(j)], outline_of(j), dt_s);
      detection_used_[static_cast<size_t>(j)] = 1;
    } else {
      ++track.misses;
      track.outline.clear();  // the next registration needs the last tick's outline
      if (track.confirmed()) track.state = TrackState::kCoasting;
    }
  }
  std::erase_if(tracks_, [this](const Track& t) {
    return t.misses > (t.confirmed() ? config_.max_misses_confirmed : config_.max_misses_tentative);
  });
  for (int j = 0; j < cols; ++j) {
    if (!detection_used_[static_cast<size_t>(j)])
      Birth(detections[static_cast<size_t>(j)], outline_of(j));
  }

  // 4. Confirmed tracks (and coasting ones, for a while) to the planner: box from the track,
  // velocity over ground in ego axes. The box's direction is the velocity's (the heading flip
  // above keeps the speed non-negative once moving).
  core::Obstacles obstacles;
  for (const Track& track : tracks_) {
    if (!track.confirmed() || track.misses > config_.coast_output_misses) continue;
    const MotionState& x = track.x();
    core::Obstacle& o = obstacles.emplace_back();
    o.id = track.id;
    o.box.centre = {x(kX), x(kY)};
    // Once moving, the box points along the velocity, also before the filter's own heading
    // flip has enough evidence (a car pulling away from a box whose yaw pointed back).
    const bool backwards = x(kSpeed) < -FlipSpeed(track);
    o.box.yaw_rad = backwards ? core::WrapAngle(x(kYaw) + core::kPi) : x(kYaw);
    o.box.length_m = track.length_m;
    o.box.width_m = track.width_m;
    o.velocity_mps = x(kSpeed) * Eigen::Vector2d(std::cos(x(kYaw)), std::sin(x(kYaw)));
    o.confirmed = true;
  }
  return obstacles;
}

}  // namespace jointsim::perception
