#pragma once
// Stage 6 (paper, "Multi-Vehicle Tracking"): tracking by detection with one IMM filter per track
// (CV, CTRV and CA models, imm.h) and global nearest neighbour association: Hungarian on the
// negative log-likelihood of the centre innovation, gated by its Mahalanobis distance
// (chi-square). Tracks are tentative until confirm_hits hits, then confirmed, then coasting while
// unseen (predicted only, and re-associated with their id when seen again). Tracks live in the
// ego frame; each tick first moves them into the current ego frame with the ego's speed and yaw
// rate (eqs. 1-4, as the SE(2) transform of ego_motion.h).

#include <span>
#include <vector>

#include "core/obstacle.h"
#include "core/pose2.h"
#include "perception/hungarian.h"
#include "perception/imm.h"
#include "perception/lshape.h"
#include "perception/registration.h"

namespace jointsim::perception {

struct TrackerConfig {
  /// The ego's odometry: its frame's origin lies this far ahead of the point whose speed it
  /// reports (EgoIncrement's lever; set by the simulator from the ego's model, like the lidar's
  /// mount; the pipeline's de-skew uses it too).
  double ego_lever_arm_m = 0.0;
  Eigen::Vector2d sensor_xy_ego = Eigen::Vector2d::Zero();  ///< the lidar in BEV (its mount)
  ImmConfig imm;
  double gate_chi2 = 9.21;  ///< gate on the squared Mahalanobis distance of the centre
                            ///< innovation (2 dof): 9.21 keeps 99 % of true associations
  double gate_m = 2.5;      ///< and never a centre further than this from the prediction
  int confirm_hits = 3;     ///< a tentative track is confirmed (handed to the planner) at k hits
  int max_misses_tentative = 1;    ///< a tentative track dies at its 2nd miss in a row
  int max_misses_confirmed = 30;   ///< a confirmed track coasts this many misses (1.5 s), then
                                   ///< dies: a car hidden behind another keeps its id (a truck
                                   ///< passing behind a queue on the CI seed 9 was gone 1.3 s)
  int coast_output_misses = 6;     ///< a coasting track is handed to the planner (predicted) for
                                   ///< this many misses at most
  double birth_exclusion_m = 2.0;  ///< no new track this close to an existing one
  bool exclude_fragments = true;   ///< no new track from a detection whose centre lies in the
                                   ///< box of a confirmed track updated this tick: a part of
                                   ///< that vehicle the clustering split off (a truck's rear
                                   ///< 4 m behind its track's centre; vehicles never overlap)
  int reclaim_misses = 3;  ///< a detection outside the gates of every track restarts the nearest
                           ///< track within birth_exclusion_m unseen this long (its prediction
                           ///< went astray behind an occluder: the id is the object's)
  double position_std_m = 0.2;  ///< measured box centre (L-shape jitter)
  /// ... of a box whose length shows whole (no end hidden, silhouette.h; not completed to the
  /// L-shape's minimum; within whole_length_tolerance_m of the track's length): measured from
  /// both ends, no far side from the track's size.
  double whole_position_std_m = 0.1;
  double whole_length_tolerance_m = 0.3;
  double yaw_std_static_rad = 0.05;     ///< box yaw of a static track: the box decides heading
  double yaw_std_moving_rad = 0.1;      ///< box yaw of a moving track (the motion helps; the
                                        ///< L-shape heading is good to ~1 deg on the town)
  double yaw_std_occluded_rad = 0.3;    ///< box yaw of a vehicle seen over another one: its
                                        ///< lowest visible edge is the shadow's (town clouds: 3.4
                                        ///< deg mean error, 10 % over 10 deg), so the heading it
                                        ///< had when seen whole (or moving) prevails
  double max_yaw_innovation_rad = 0.5;  ///< box yaw further off (mod pi) is not used ...
  int yaw_reseed_updates = 2;  ///< ... unless this many updates in a row say so: then the track's
                               ///< heading was wrong (born from a bad box, or turned by a jump
                               ///< of the centre) and restarts from the box's
  double reseed_min_length_m = 1.5;  ///< boxes of clusters this long at least (a vehicle's end)
  /// ... or this long when an end is hidden (silhouette.h): a car's end seen across it, its
  /// side behind a van.
  double cut_reseed_min_length_m = 3.0;
  double moving_speed_mps = 1.0;  ///< faster tracks are "moving"
  double flip_speed_mps = 0.1;    ///< a track whose speed is below minus this (and below minus
                                  ///< twice its std) turns around: vehicles drive forwards, and a
                                  ///< car pulling away from a box whose yaw (mod pi) pointed back
                                  ///< should show its heading before it reaches walking pace
  int settled_heading_updates = 20;  ///< a track updated this many times while moving forwards
                                     ///< (faster than moving_speed_mps) has a settled heading ...
  double settled_flip_speed_mps = 1.0;  ///< ... and turns around only below minus this: a car
                                        ///< seen driving one way does not reverse at walking
                                        ///< pace, its box centre jumping back does (a follower
                                        ///< seen from the front as it stops: 0.4 m in 3 frames)
  int unturn_forward_updates = 5;       ///< a track updated this many times moving forwards takes a
                                        ///< short cluster's end-on-turned box unturned (Unturned)
  int motion_window_updates = 20;       ///< a track whose measured centre moved, over this many
                                        ///< updates, ...
  double motion_reseed_speed_mps = 2.0;    ///< ... faster than this ...
  double motion_reseed_angle_rad = 0.785;  ///< ... this far off its axis (mod pi) restarts its
                                           ///< heading along the motion: a car seen from its
                                           ///< side as a short box across it (30 m, 22 points)
                                           ///< kept a heading 90 deg off and no speed while it
                                           ///< drove away at 4 m/s; the CV/CTRV/CA models move
                                           ///< only along the heading, so the filter cannot
                                           ///< correct it itself
  double init_speed_std_mps = 8.0;         ///< unknown speed at birth (0 +- 8 m/s)
  /// A reclaimed track (Reclaim) keeps its speed as the prior mean, with the coasting filter's
  /// std but at least this: with the birth's 8 m/s, one completed centre of a car half hidden
  /// behind another read a 4 m/s car as reversing and turned its track round (the 5-minute drive).
  double reclaim_speed_std_mps = 2.0;
  double init_yaw_std_rad = 0.3;
  double init_yaw_rate_std_radps = 0.3;
  double init_accel_std_mps2 = 2.0;
  double max_length_m = 8.0;       ///< the per-track size never grows beyond these (a truck 7.4 m)
  double max_width_m = 2.8;        ///< (a truck with its mirrors)
  double size_gain_grow = 0.3;     ///< a larger extent is adopted quickly (partial views
  double size_gain_shrink = 0.02;  ///< only ever show less), a smaller one very slowly
  /// A speed measured from the outlines of a track's clusters in consecutive frames
  /// (registration.h), when Update is given the detections' outlines.
  RegistrationConfig registration;
};

enum class TrackState {
  kTentative,  ///< fewer than confirm_hits hits: not handed to the planner
  kConfirmed,  ///< confirmed and seen this tick
  kCoasting,   ///< confirmed, unseen for 1..max_misses_confirmed ticks: predicted only
};

struct Track {
  int id = -1;
  ImmFilter filter;
  double length_m = 4.0;  ///< robust upper estimate of the extents seen (vehicles keep size)
  double width_m = 1.7;
  int hits = 0;
  int misses = 0;             ///< consecutive
  int yaw_disagreements = 0;  ///< consecutive updates whose box yaw was not used
  int forward_updates = 0;    ///< updates faster than moving_speed_mps since the heading was set
  Eigen::Vector2d motion_anchor = Eigen::Vector2d::Zero();  ///< a measured centre (current ego
                                                            ///< frame), ...
  int motion_anchor_age = -1;     ///< ... the age it was measured at (-1: none) ...
  int motion_anchor_updates = 0;  ///< ... and the updates since
  int age = 0;                    ///< ticks since birth
  /// The outline of the cluster of the last update (registration.h), moved into the current ego
  /// frame with the track, and the track's centre then; empty when the track was not updated
  /// in the last tick, or its detection was seen over another vehicle.
  std::vector<Eigen::Vector2d> outline;
  Eigen::Vector2d outline_centre = Eigen::Vector2d::Zero();
  TrackState state = TrackState::kTentative;
  bool updated = false;  ///< had a detection this tick

  const MotionState& x() const { return filter.combined.x; }  ///< the IMM's combined estimate
  bool confirmed() const { return state != TrackState::kTentative; }
};

/// A confirmed track in motion predicted to the current frame: what object-level de-skew needs.
struct TrackMotion {
  core::OrientedBox box;                                   ///< current ego frame
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();  ///< over the ground, ego axes
  double yaw_rate_radps = 0.0;                             ///< over the ground
};

class Tracker {
 public:
  explicit Tracker(const TrackerConfig& config = {}) : config_(config) {}

  /// One tick: ego-motion compensation over dt, prediction, association, update, births and
  /// deletions. Returns the confirmed tracks as obstacles in the current ego frame. `outlines`:
  /// one per detection (ExtractOutline of its cluster), or none (no speed measurement).
  core::Obstacles Update(const std::vector<BoxFit>& detections, double ego_speed_mps,
                         double ego_yaw_rate_radps, double dt_s,
                         std::span<const Outline> outlines = {});

  /// The confirmed tracks faster than min_speed_mps, predicted over dt into the current ego
  /// frame as the next Update will move them (the IMM prediction, the same ego arc), without
  /// changing any track.
  std::vector<TrackMotion> PredictMoving(double ego_speed_mps, double ego_yaw_rate_radps,
                                         double dt_s, double min_speed_mps) const;

  const std::vector<Track>& tracks() const { return tracks_; }
  void Reset();

 private:
  /// Where the detection puts the track's centre: the track's size anchored at the seen corner,
  /// or at the end seen whole when the other is hidden (silhouette.h).
  Eigen::Vector2d MeasuredCentre(const Track& track, const BoxFit& detection,
                                 bool* axes_agree) const;
  /// The detection's axes agree with the track's, no end of it is hidden, its box is as long as
  /// seen (not completed), and as long as the track (within whole_length_tolerance_m): it shows
  /// both ends of the vehicle.
  bool ShowsWholeLength(const Track& track, const BoxFit& detection, bool axes_agree) const;
  /// The detection as the filter's measurement: centre, box yaw aligned with the track's (mod
  /// pi), used when the axes agree, with the noise of the track's situation.
  PoseMeasurement Measurement(const Track& track, const Eigen::Vector2d& centre,
                              const BoxFit& detection, bool axes_agree) const;
  /// The detection as the track takes it: a short cluster whose box the L-shape stage turned
  /// end-on (its length along the line of sight) is taken unturned, completed along its
  /// observed axes to the track's size, when the track has moved forwards for
  /// unturn_forward_updates updates along those axes and not the turned box's. Far cars crossing
  /// the line of sight show a short piece of their side (30-48 m on the 5-minute drive: 95 frames
  /// of missed vehicles whose turned box lay 90 deg off). `scratch` holds the unturned fit when it
  /// is returned.
  const BoxFit& Unturned(const Track& track, const BoxFit& detection, BoxFit& scratch) const;
  /// The association's cost: the centre innovation's negative log-likelihood (squared
  /// Mahalanobis distance + log det S), or kForbidden outside the chi-square gate or gate_m.
  double AssociationCost(const Track& track, const BoxFit& seen) const;
  void UpdateTrack(Track& track, const BoxFit& seen, const Outline* outline, double dt_s);
  /// The speed the outline's shift since the last tick measures, as a filter update (when the
  /// registration succeeds, measures the heading's direction and passes the gate).
  void UpdateSpeed(Track& track, const Outline& outline, double dt_s);
  /// The track keeps the outline for the next tick (none: it forgets the last one).
  static void KeepOutline(Track& track, const BoxFit& detection, const Outline* outline);
  /// The track's heading restarts from the box's (the direction nearer its motion), its speed
  /// from the motion along it, its size from the box.
  void ReseedHeading(Track& track, const BoxFit& detection) const;
  /// Over each motion_window_updates, the measured centre's motion: restarts the heading and
  /// speed along it when it is fast and off the track's axis.
  void FollowMotion(Track& track, const Eigen::Vector2d& centre, double dt_s) const;
  /// The speed below minus which the track turns around (flip_speed_mps, or
  /// settled_flip_speed_mps once its heading is settled).
  double FlipSpeed(const Track& track) const;
  /// The track's filter restarts at the centre, yaw and speed with the birth covariance (the
  /// speed's std init_speed_std_mps, or speed_std_mps when positive).
  void Initialise(Track& track, const Eigen::Vector2d& centre, double yaw_rad,
                  double speed_mps = 0.0, double speed_std_mps = 0.0) const;
  /// An unassociated detection: restarts the nearest confirmed track within birth_exclusion_m
  /// unseen for reclaim_misses (Reclaim), else is dropped next to any track (a split cluster,
  /// or a jump the gate refused) or centred in the box of a confirmed track updated this tick
  /// (exclude_fragments), else starts a track.
  void Birth(const BoxFit& detection, const Outline* outline);
  /// The track restarts at the detection with its id, keeping its speed as the prior mean
  /// (reclaim_speed_std_mps).
  void Reclaim(Track& track, const BoxFit& detection, const Outline* outline) const;
  /// The previous ego frame seen from the current one after driving dt (trapezoidal speed and
  /// yaw rate over the frame, as Update uses).
  core::Pose2 CurrentFromPrevious(double ego_speed_mps, double ego_yaw_rate_radps,
                                  double dt_s) const;

  TrackerConfig config_;
  std::vector<Track> tracks_;  ///< in birth (id) order
  int next_id_ = 0;
  bool has_previous_ego_ = false;
  double previous_speed_mps_ = 0.0;
  double previous_yaw_rate_radps_ = 0.0;
  std::vector<double> cost_;
  std::vector<int> track_to_detection_;
  std::vector<char> detection_used_;
  HungarianWorkspace hungarian_;
  RegistrationWorkspace registration_ws_;
  std::vector<Eigen::Vector2d> turned_;  ///< UpdateSpeed's previous outline, turned
};

}  // namespace jointsim::perception
