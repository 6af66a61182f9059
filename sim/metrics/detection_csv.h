#pragma once
// detections.csv (METRICS.md "Detection"): one row per (frame, ground-truth vehicle within the
// widest row) with its matched prediction, and one per unmatched prediction. The header and
// every row come from one column list (sim/output/csv.h); an absent value is an empty cell.

#include <cmath>
#include <cstdint>
#include <span>

#include "core/obstacle.h"
#include "sim/common/csv.h"

namespace jointsim::sim {

struct DetectionCsvRow {
  int64_t frame = 0;
  double time_s = 0.0;
  double range_m = NAN;  ///< of the ground truth, or of the prediction on a prediction-only row
  // Ground truth (absent on a prediction-only row).
  int gt_id = -1;
  int visible = -1;    ///< 1 when the lidar has returns on it
  int gt_points = -1;  ///< its returns this frame
  double gt_speed_mps = NAN;
  core::OrientedBox gt_box{Eigen::Vector2d(NAN, NAN), NAN, NAN, NAN};
  Eigen::Vector2d gt_velocity_mps{NAN, NAN};
  // The prediction (absent when none was matched).
  int pred_id = -1;
  core::OrientedBox pred_box{Eigen::Vector2d(NAN, NAN), NAN, NAN, NAN};
  double pred_speed_mps = NAN;
  double pred_range_m = NAN;
  Eigen::Vector2d pred_velocity_mps{NAN, NAN};
  /// Frames, up to and including this one, the track was a confirmed prediction within 50 m
  /// (the score sAMOTA / AMOTA rank predictions by).
  int64_t pred_age_frames = -1;
  // Errors of a matched pair.
  double iou = NAN;
  double yaw_err_deg = NAN;  ///< orientation, period pi
  double speed_err_mps = NAN;
  double heading_err_deg = NAN;  ///< direction of travel, period 2 pi; moving ground truth only
  double velocity_err_mps = NAN;
  double centre_dist_m = NAN;  ///< BEV centre distance of the pair (MOTP)
};

/// detections.csv's columns, in file order.
std::span<const CsvColumn<DetectionCsvRow>> DetectionCsvColumns();

}  // namespace jointsim::sim
