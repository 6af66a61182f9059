#include "sim/metrics/detection_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>

#include "core/pose2.h"
#include "sim/metrics/bev_iou.h"

namespace jointsim::sim {
namespace {

constexpr double kGateM = 2.0;            // METRICS.md: matching gate on centre distance
constexpr double kDynamicSpeedMps = 0.5;  // METRICS.md: "Dyn." rows
constexpr double kMaxRangeM = 50.0;       // the widest row

// |yaw_p - yaw_g| with period pi (a box's orientation), in degrees.
double OrientationErrorDeg(double yaw_pred, double yaw_gt) {
  const double e = std::abs(core::WrapAngle(yaw_pred - yaw_gt));
  return std::min(e, core::kPi - e) * 180.0 / core::kPi;
}

// |yaw_p - yaw_g| with period 2 pi (the direction of travel), in degrees.
double HeadingErrorDeg(double yaw_pred, double yaw_gt) {
  return std::abs(core::WrapAngle(yaw_pred - yaw_gt)) * 180.0 / core::kPi;
}

nlohmann::ordered_json MeanStd(const std::vector<double>& x) {
  if (x.empty()) return {{"mean", nullptr}, {"std", nullptr}};
  const double n = static_cast<double>(x.size());
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  return {{"mean", mean}, {"std", std::sqrt(var / n)}};
}

}  // namespace

const std::vector<DetectionRowSpec>& DetectionRows() {
  static const std::vector<DetectionRowSpec> kRows = {
      {"r20", "R=20", 20.0, false},         {"r15", "R=15", 15.0, false},
      {"dyn_r20", "Dyn. R=20", 20.0, true}, {"dyn_r15", "Dyn. R=15", 15.0, true},
      {"r30", "R=30", 30.0, false},         {"r50", "R=50", 50.0, false}};
  return kRows;
}

DetectionEvaluator::DetectionEvaluator(const Eigen::Vector2d& lidar_xy_ego)
    : lidar_xy_(lidar_xy_ego), rows_(DetectionRows().size()) {
  csv_ =
      "frame,time_s,gt_id,range_m,visible,gt_points,gt_speed_mps,gt_x_m,gt_y_m,gt_yaw_rad,"
      "gt_length_m,gt_width_m,pred_id,pred_x_m,pred_y_m,pred_yaw_rad,pred_length_m,pred_width_m,"
      "pred_speed_mps,iou,yaw_err_deg,speed_err_mps,pred_range_m,gt_vx_mps,gt_vy_mps,pred_vx_mps,"
      "pred_vy_mps,heading_err_deg,velocity_err_mps\n";
}

void DetectionEvaluator::AddFrame(int64_t frame, double time_s,
                                  const std::vector<GroundTruthView>& truth,
                                  const core::Obstacles& predictions) {
  ++frames_;
  // Candidates: visible ground truth and confirmed predictions within the widest row.
  gt_index_.clear();
  pred_index_.clear();
  const auto range = [&](const core::OrientedBox& b) { return (b.centre - lidar_xy_).norm(); };
  for (size_t i = 0; i < truth.size(); ++i) {
    if (truth[i].points > 0 && range(truth[i].box) <= kMaxRangeM) gt_index_.push_back(i);
  }
  for (size_t j = 0; j < predictions.size(); ++j) {
    if (predictions[j].confirmed && range(predictions[j].box) <= kMaxRangeM)
      pred_index_.push_back(j);
  }
  // One Hungarian matching per frame on centre distance, gated at 2 m; every row counts the
  // pairs whose ground truth it holds (so all rows are recomputable from detections.csv).
  const int rows = static_cast<int>(gt_index_.size());
  const int cols = static_cast<int>(pred_index_.size());
  cost_.assign(static_cast<size_t>(rows) * static_cast<size_t>(cols), 0.0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double d = (truth[gt_index_[static_cast<size_t>(r)]].box.centre -
                        predictions[pred_index_[static_cast<size_t>(c)]].box.centre)
                           .norm();
      cost_[static_cast<size_t>(r * cols + c)] = d < kGateM ? d : 1e9;
    }
  }
  perception::SolveAssignment(cost_, rows, cols, 1e9, workspace_, match_);
  std::vector<int> pred_match(static_cast<size_t>(cols), -1);
  for (int r = 0; r < rows; ++r) {
    if (match_[static_cast<size_t>(r)] >= 0)
      pred_match[static_cast<size_t>(match_[static_cast<size_t>(r)])] = r;
  }

  char line[768];
  const auto& specs = DetectionRows();
  for (size_t i = 0; i < truth.size(); ++i) {
    const GroundTruthView& g = truth[i];
    const double r_gt = range(g.box);
    if (r_gt > kMaxRangeM) continue;
    const auto it = std::find(gt_index_.begin(), gt_index_.end(), i);
    const int row = it == gt_index_.end() ? -1 : static_cast<int>(it - gt_index_.begin());
    const int col = row >= 0 ? match_[static_cast<size_t>(row)] : -1;
    const core::Obstacle* p =
        col >= 0 ? &predictions[pred_index_[static_cast<size_t>(col)]] : nullptr;
    const double iou = p ? BevIoU(g.box, p->box) : 0.0;
    const double yaw_err = p ? OrientationErrorDeg(p->box.yaw_rad, g.box.yaw_rad) : 0.0;
    const double speed_err = p ? std::abs(p->speed_mps() - g.speed_mps()) : 0.0;
    const bool moving = g.speed_mps() > kDynamicSpeedMps;
    const double heading_err = p ? HeadingErrorDeg(p->box.yaw_rad, g.box.yaw_rad) : 0.0;
    const double velocity_err = p ? (p->velocity_mps - g.velocity_mps).norm() : 0.0;
    for (size_t k = 0; k < specs.size(); ++k) {
      if (r_gt > specs[k].range_m || (specs[k].dynamic && !moving)) continue;
      RowStats& s = rows_[k];
      ++s.gt_all;
      if (g.points == 0) continue;
      ++s.gt;
      if (!p) continue;
      ++s.tp;
      s.iou_sum += iou;
      s.yaw_err_deg.push_back(yaw_err);
      s.speed_err_mps.push_back(speed_err);
      s.velocity_err_mps.push_back(velocity_err);
      if (moving) s.heading_err_deg.push_back(heading_err);
    }
    int n =
        std::snprintf(line, sizeof line, "%lld,%.2f,%d,%.4f,%d,%d,%.4f,%.4f,%.4f,%.5f,%.3f,%.3f,",
                      static_cast<long long>(frame), time_s, g.actor, r_gt, g.points > 0 ? 1 : 0,
                      g.points, g.speed_mps(), g.box.centre.x(), g.box.centre.y(), g.box.yaw_rad,
                      g.box.length_m, g.box.width_m);
    if (p) {
      std::snprintf(line + n, sizeof line - static_cast<size_t>(n),
                    "%d,%.4f,%.4f,%.5f,%.3f,%.3f,%.4f,%.9f,%.9f,%.9f,%.9f,%.6f,%.6f,%.6f,%.6f,",
                    p->id, p->box.centre.x(), p->box.centre.y(), p->box.yaw_rad, p->box.length_m,
                    p->box.width_m, p->speed_mps(), iou, yaw_err, speed_err, range(p->box),
                    g.velocity_mps.x(), g.velocity_mps.y(), p->velocity_mps.x(),
                    p->velocity_mps.y());
      n = static_cast<int>(std::strlen(line));
      if (moving) {
        std::snprintf(line + n, sizeof line - static_cast<size_t>(n), "%.9f,%.9f\n", heading_err,
                      velocity_err);
      } else {
        std::snprintf(line + n, sizeof line - static_cast<size_t>(n), ",%.9f\n", velocity_err);
      }
    } else {
      std::snprintf(line + n, sizeof line - static_cast<size_t>(n), ",,,,,,,,,,,%.6f,%.6f,,,,\n",
                    g.velocity_mps.x(), g.velocity_mps.y());
    }
    csv_ += line;
  }
  UpdateTracking(truth, predictions);
  // Predictions no ground truth was matched to: false positives in every row that holds them.
  for (int c = 0; c < cols; ++c) {
    const core::Obstacle& p = predictions[pred_index_[static_cast<size_t>(c)]];
    const double r_p = range(p.box);
    const int r = pred_match[static_cast<size_t>(c)];
    for (size_t k = 0; k < specs.size(); ++k) {
      if (specs[k].dynamic || r_p > specs[k].range_m) continue;
      const bool matched_here =
          r >= 0 && range(truth[gt_index_[static_cast<size_t>(r)]].box) <= specs[k].range_m;
      if (!matched_here) ++rows_[k].fp;
    }
    if (r >= 0) continue;
    std::snprintf(
        line, sizeof line,
        "%lld,%.2f,,%.9f,,,,,,,,,%d,%.4f,%.4f,%.5f,%.3f,%.3f,%.4f,,,,%.9f,,,%.6f,%.6f,,\n",
        static_cast<long long>(frame), time_s, r_p, p.id, p.box.centre.x(), p.box.centre.y(),
        p.box.yaw_rad, p.box.length_m, p.box.width_m, p.speed_mps(), r_p, p.velocity_mps.x(),
        p.velocity_mps.y());
    csv_ += line;
  }
}

void DetectionEvaluator::UpdateTracking(const std::vector<GroundTruthView>& truth,
                                        const core::Obstacles& predictions) {
  for (size_t c = 0; c < pred_index_.size(); ++c)
    ++frames_per_track_[predictions[pred_index_[c]].id];
  for (size_t r = 0; r < gt_index_.size(); ++r) {
    const auto actor = static_cast<size_t>(truth[gt_index_[r]].actor);
    if (actor >= last_match_id_.size()) {
      last_match_id_.resize(actor + 1, -1);
      matched_last_frame_.resize(actor + 1, 0);
    }
    const int col = match_[r];
    if (col < 0) {
      matched_last_frame_[actor] = 0;
      continue;
    }
    const int id = predictions[pred_index_[static_cast<size_t>(col)]].id;
    if (last_match_id_[actor] >= 0 && id != last_match_id_[actor]) ++id_switches_;
    if (last_match_id_[actor] >= 0 && !matched_last_frame_[actor]) ++fragmentations_;
    last_match_id_[actor] = id;
    matched_last_frame_[actor] = 1;
  }
}

nlohmann::ordered_json DetectionEvaluator::ToJson() const {
  using Json = nlohmann::ordered_json;
  Json rows = Json::array();
  Json by_row;
  const auto ratio = [](int64_t a, int64_t b) {
    return b > 0 ? Json(double(a) / double(b)) : Json(nullptr);
  };
  for (size_t k = 0; k < rows_.size(); ++k) {
    const RowStats& s = rows_[k];
    const DetectionRowSpec& spec = DetectionRows()[k];
    Json row;
    row["name"] = spec.name;
    row["range_m"] = spec.range_m;
    row["dynamic"] = spec.dynamic;
    row["gt"] = s.gt;
    row["gt_all"] = s.gt_all;
    row["tp"] = s.tp;
    row["fp"] = spec.dynamic ? Json(nullptr) : Json(s.fp);
    row["recall"] = ratio(s.tp, s.gt);
    row["recall_all"] = ratio(s.tp, s.gt_all);
    row["precision"] = spec.dynamic ? Json(nullptr) : ratio(s.tp, s.tp + s.fp);
    row["miou"] = s.tp > 0 ? Json(s.iou_sum / double(s.tp)) : Json(nullptr);
    const Json yaw = MeanStd(s.yaw_err_deg);
    const Json speed = MeanStd(s.speed_err_mps);
    row["yaw_err_deg_mean"] = yaw["mean"];
    row["yaw_err_deg_std"] = yaw["std"];
    row["speed_err_mean"] = speed["mean"];
    row["speed_err_std"] = speed["std"];
    const Json heading = MeanStd(s.heading_err_deg);
    const Json velocity = MeanStd(s.velocity_err_mps);
    row["heading_err_deg_mean"] = heading["mean"];
    row["heading_err_deg_std"] = heading["std"];
    row["heading_tp"] = s.heading_err_deg.size();
    row["velocity_err_mean"] = velocity["mean"];
    row["velocity_err_std"] = velocity["std"];
    rows.push_back(row);
    by_row[spec.id] = row;
  }
  double lifetime = 0.0;
  for (const auto& [id, frames] : frames_per_track_) lifetime += static_cast<double>(frames);
  Json tracking;
  tracking["id_switches"] = id_switches_;
  tracking["fragmentations"] = fragmentations_;
  tracking["tracks"] = frames_per_track_.size();
  tracking["mean_track_lifetime_frames"] =
      frames_per_track_.empty() ? Json(nullptr) : Json(lifetime / double(frames_per_track_.size()));
  return {{"frames", frames_},
          {"gate_m", kGateM},
          {"rows", rows},
          {"by_row", by_row},
          {"tracking", tracking}};
}

}  // namespace jointsim::sim
