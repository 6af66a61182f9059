#pragma once
// trace.csv: one row per tick (DESIGN.md "Metrics and outputs"), kept on disk while the run goes
// (core/spool.h) and written atomically at the end. Header and row come from one column list
// (sim/output/csv.h).

#include <cstdint>
#include <ostream>
#include <span>
#include <string>

#include "core/spool.h"
#include "sim/common/csv.h"
#include "sim/metrics/ego_evaluation.h"
#include "sim/tick_record.h"

namespace jointsim::sim {

/// One trace.csv row: the ego after the tick, its decision and the ground-truth lead.
struct TraceRow {
  double time_s = 0.0;  ///< the end of the tick
  double ego_x_m = 0.0;
  double ego_y_m = 0.0;
  double ego_yaw_rad = 0.0;
  double ego_speed_mps = 0.0;
  double target_speed_mps = 0.0;
  EgoCase speed_case = EgoCase::kFree;
  int lead_id = -1;             ///< -1: not following (empty cells)
  double lead_speed_mps = NAN;  ///< NaN: empty
  double following_distance_m = NAN;
  double time_headway_s = NAN;  ///< gap / ego speed, above 1 m/s
  double ttc_s = NAN;           ///< gap / closing speed, above 0.1 m/s
  bool collision = false;       ///< the ego began a contact this tick
  /// The obstacle blocking the planned path (a track id with lidar perception, an actor id with
  /// ground truth; -1: none, empty) and whether that blocking was phantom or a true blocker was
  /// missed (lidar perception: EgoEvaluation).
  int blocking_id = -1;
  bool phantom_blocking = false;
  bool missed_blocking = false;
};

/// The row of a tick from its record and the ego's evaluation.
TraceRow MakeTraceRow(const TickRecord& record, const EgoEvaluation& ego);

/// trace.csv's columns, in file order.
std::span<const CsvColumn<TraceRow>> TraceColumns();

class TraceWriter {
 public:
  TraceWriter();
  void Append(const TraceRow& row);
  /// The header and every row appended so far.
  void WriteCsv(std::ostream& out) const;

 private:
  core::Spool csv_;
  std::string row_;  ///< scratch
};

}  // namespace jointsim::sim
