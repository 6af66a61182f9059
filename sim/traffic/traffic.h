#pragma once
// NPC traffic: drivers that follow lanes with the IDM, choose turns from the seeded generator,
// obey traffic lights and take turns at junctions through a first-come reservation of connector
// lanes (a driver enters a junction only when no conflicting connector is held and its exit lane
// has room, so drivers neither collide nor lock each other out).

#include <cstdint>
#include <vector>

#include "core/oriented_box.h"
#include "core/pose2.h"
#include "core/random.h"
#include "sim/town/town.h"
#include "sim/traffic/idm.h"
#include "sim/traffic/junction_reservation.h"
#include "sim/traffic/traffic_config.h"
#include "sim/vehicle/vehicle_model.h"

namespace jointsim::sim {

struct DriverSpec {
  int actor_id = -1;
  const VehicleModel* model = nullptr;
  int lane_id = -1;
  double s_m = 0.0;  ///< arc length of the vehicle centre on the lane
  double speed_mps = 0.0;
  double speed_factor = 1.0;  ///< desired speed = factor x lane speed cap
  /// Driven from outside (the planner-driven ego): traffic neither accelerates nor moves it,
  /// but keeps it in the lanes' occupancy (so others follow it) and in junction reservations.
  bool external = false;
  /// Scripted actors: drives through junctions without asking (a red-light runner or a car
  /// that does not yield), so the ego must cope on its own.
  bool ignore_junctions = false;
};

/// What binds a driver's acceleration this tick.
enum class DriveCase : uint8_t { kFree, kFollowing, kStopLine };
const char* DriveCaseName(DriveCase c);

struct DriverStatus {
  int actor_id = -1;
  int lane_id = -1;
  double s_m = 0.0;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  double desired_speed_mps = 0.0;
  core::Pose2 T_world_vehicle;
  DriveCase drive_case = DriveCase::kFree;
  int leader_actor = -1;      ///< the vehicle followed, -1 if none within look-ahead
  double leader_gap_m = 0.0;  ///< bumper to bumper along the path
  double leader_speed_mps = 0.0;
  bool held_by_red = false;  ///< its next stop line shows red (or yellow it must stop for)
};

class Traffic {
 public:
  Traffic(const Town& town, const IdmConfig& idm, uint64_t seed);

  /// Adds a driver; drivers are stepped in the order added (actor id order).
  void AddDriver(const DriverSpec& spec);

  /// External drivers: where the vehicle is this tick. lanes_ahead[0] is the lane it is on,
  /// then its route's next lanes (at least up to the next junction's exit).
  void SetExternalState(int driver, const std::vector<int>& lanes_ahead, double s_m,
                        double speed_mps, const core::Pose2& T_world_vehicle);

  /// Scripted actors (events): a speed to reach, or a lane change to the neighbouring lane of
  /// the same direction over duration_s (side: +1 left, -1 right). Returns false when there
  /// is no such neighbour lane.
  void SetSpeedScript(int driver, const SpeedScript& script);
  bool StartLaneChange(int driver, int side, double duration_s);
  /// The road lane beside `lane` in the same direction (side +1 left, -1 right), or -1.
  int NeighbourLane(int lane, int side) const;

  /// Distance from the driver's front bumper to the stop line it may not pass (a red light or
  /// a junction not granted to it yet), or a negative value when there is none.
  double StopLineDistance(int driver) const;

  /// Advances every driver by dt from the state at time t (all decisions use the state at t).
  void Step(double t_s, double dt_s);

  const std::vector<DriverStatus>& drivers() const { return status_; }
  /// The connector conflicts this traffic uses (see ConnectorConflicts).
  const std::vector<int>& ConflictsOf(int lane_id) const {
    return conflicts_[static_cast<size_t>(lane_id)];
  }
  const std::vector<double>& lane_speed_caps() const { return lane_speed_cap_; }
  /// Posted limit capped by the lane's curvature (lateral acceleration <= 2.5 m/s^2, see
  /// traffic.cpp).
  double LaneSpeedCap(int lane_id) const { return lane_speed_cap_[static_cast<size_t>(lane_id)]; }

 private:
  struct Driver {
    const VehicleModel* model = nullptr;
    double speed_factor = 1.0;
    std::vector<int> path;  ///< path[0]: current lane; then the planned lanes
    int previous_lane = -1;
    uint64_t choices = 0;        ///< turn choices drawn so far (counter for the generator)
    int granted_connector = -1;  ///< connector reserved at the next/current junction
    int64_t request_tick = -1;   ///< tick of the first request at the next junction
    bool external = false;
    bool ignore_junctions = false;
    bool scripted = false;
    SpeedScript script;
    // A lane change in progress: from path[0] toward change_to, progress in [0, 1].
    int change_to = -1;
    double change_progress = 0.0;
    double change_duration_s = 3.0;  ///< set by StartLaneChange
  };
  struct Occupant {
    double s_m;
    int driver;
    bool operator<(const Occupant& o) const {
      return s_m < o.s_m || (s_m == o.s_m && driver < o.driver);
    }
  };

  struct Leader {
    int driver = -1;
    double gap_m = 0.0;
  };
  // Bookkeeping and car following (traffic.cpp).
  void ExtendPath(size_t driver);
  void BuildOccupancy();
  Leader FindLeader(size_t driver) const;
  void ComputeAcceleration(size_t driver, double t_s);
  double FollowScript(size_t driver, const Leader& leader) const;
  double SlowForCapsAhead(size_t driver, double accel_mps2) const;
  double StopForLine(size_t driver, double t_s, double accel_mps2);
  void Integrate(size_t driver, double dt_s);
  void AdvanceLaneChange(size_t driver, double dt_s);
  // Junction reservation (traffic_junctions.cpp).
  bool SignalAllows(size_t driver, double t_s) const;
  bool MustStopAtLine(size_t driver) const;
  void ReleaseGrants(double t_s);
  void GrantJunctions(double t_s);
  void CollectJunctionRequests();
  bool FirstInLane(size_t driver) const;
  bool ExitHasRoom(size_t driver, int connector) const;
  double DistanceToStopLine(size_t driver) const;

  const Town& town_;
  IdmConfig idm_;
  core::CounterRng route_rng_;
  std::vector<double> lane_speed_cap_;
  std::vector<std::vector<int>> conflicts_;
  std::vector<Driver> drivers_;
  std::vector<DriverStatus> status_;
  std::vector<std::vector<Occupant>> occupancy_;  ///< per lane, sorted by s
  std::vector<int> connector_holders_;            ///< per lane: drivers holding it (connectors)
  std::vector<size_t> requesters_;                ///< scratch
  std::vector<int> blocked_;                      ///< scratch: connectors waited for, per junction
  int64_t tick_ = 0;
  double dt_s_ = 0.05;  ///< the step of the current tick, set by Step (0.05 s: DESIGN.md dt)
};

}  // namespace jointsim::sim
