#pragma once
// Per-frame evaluation of lidar perception against ground truth (METRICS.md "Detection and
// tracking"): the vehicles the lidar hit, the confirmed tracks perception handed on, one
// Hungarian matching on BEV centre distance (gate 2 m) per frame, and per range row recall,
// precision, mIoU, orientation and speed errors, heading error of moving vehicles and the
// velocity vector's error, and the tracking figures (CLEAR-MOT, IDF1, sAMOTA / AMOTA;
// sim/metrics/mot_eval.h). detections.csv holds every (frame, ground truth, prediction) row
// those figures are computed from.

#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "core/obstacle.h"
#include "core/spool.h"
#include "perception/hungarian.h"
#include "sim/metrics/mot_eval.h"

namespace jointsim::sim {

struct DetectionCsvRow;

/// A vehicle as the evaluation sees it in one frame (ego frame, at the time of the scan).
struct GroundTruthView {
  int actor = -1;
  core::OrientedBox box;
  /// Velocity over the ground in the ego frame's axes (m/s), as core::Obstacle::velocity_mps.
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  int points = 0;  ///< lidar returns on it this frame (0: not visible)
  double speed_mps() const { return velocity_mps.norm(); }
};

/// The rows of the paper's Table II plus 30 and 50 m.
struct DetectionRowSpec {
  std::string id;    ///< key in metrics.json's detection.by_row ("r20", "dyn_r15")
  std::string name;  ///< as the paper's table writes it
  double range_m = 20.0;
  bool dynamic = false;  ///< only ground truth faster than 0.5 m/s
  /// Whether a ground-truth vehicle at this range and speed is in the row's set G.
  bool HoldsTruth(double range_m_gt, double speed_mps) const;
};
const std::vector<DetectionRowSpec>& DetectionRows();

class DetectionEvaluator {
 public:
  /// lidar_xy_ego: the lidar's mount in the ego frame; ranges are measured from it.
  explicit DetectionEvaluator(const Eigen::Vector2d& lidar_xy_ego);

  void AddFrame(int64_t frame, double time_s, const std::vector<GroundTruthView>& truth,
                const core::Obstacles& predictions);

  /// One frame's weather false returns: `weather_points` of the cloud are labelled weather;
  /// perception's weather filter removed `removed` points, `removed_weather` of them weather.
  void AddWeather(int64_t weather_points, int64_t removed, int64_t removed_weather);

  nlohmann::ordered_json ToJson() const;
  /// detections.csv: the header and every row so far (kept on disk while the run goes).
  void WriteCsv(std::ostream& out) const { csv_.WriteTo(out); }

 private:
  struct RowStats {
    int64_t gt = 0, gt_all = 0, tp = 0, fp = 0;
    double iou_sum = 0.0;
    /// The errors of one true positive (kept on disk while the run goes).
    struct Errors {
      double yaw_err_deg, speed_err_mps, velocity_err_mps;
      double heading_err_deg;  ///< moving ground truth only, else NaN
    };
    core::SpooledVector<Errors> errors;
  };
  /// One visible ground truth (kind 0) or confirmed prediction (kind 1) of a frame, in the
  /// order the frame's matching took them, for the tracking figures (kept on disk).
  struct MotRecord {
    int64_t frame;
    double time_s;
    int32_t kind, id;
    double x, y, range_m;
    int64_t age_frames;  ///< predictions: the sAMOTA score
    uint32_t rows;       ///< ground truth: bit k set when in row k's G
  };
  void WriteRow(const DetectionCsvRow& row);
  std::vector<MotFrame> LoadMotFrames() const;
  void UpdateTracking(const std::vector<GroundTruthView>& truth,
                      const core::Obstacles& predictions);

  Eigen::Vector2d lidar_xy_;
  std::vector<RowStats> rows_;
  // Tracking (METRICS.md): per actor, the prediction id it was last matched to and whether it
  // was matched in the previous frame; frames each prediction id was handed on.
  std::vector<int> last_match_id_;
  std::vector<char> matched_last_frame_;
  int64_t id_switches_ = 0;
  int64_t fragmentations_ = 0;
  std::map<int, int64_t> frames_per_track_;
  core::SpooledVector<MotRecord> mot_records_;
  core::Spool csv_;
  std::string csv_row_;  ///< scratch
  int64_t frames_ = 0;
  int64_t weather_points_ = 0, filter_removed_ = 0, filter_removed_weather_ = 0;
  // Per-frame scratch, reused.
  std::vector<size_t> gt_index_, pred_index_;
  std::vector<double> cost_;
  std::vector<int> match_;
  std::vector<int64_t> age_;  ///< per prediction column: its track age in frames
  perception::HungarianWorkspace workspace_;
};

}  // namespace jointsim::sim
