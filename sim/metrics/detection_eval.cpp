#include "sim/metrics/detection_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>

#include "core/pose2.h"
#include "sim/metrics/bev_iou.h"
#include "sim/metrics/detection_csv.h"
#include "sim/metrics/mot_eval.h"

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

void SetPrediction(const core::Obstacle& p, double range_m, int64_t age_frames,
                   DetectionCsvRow& row) {
  row.pred_id = p.id;
  row.pred_age_frames = age_frames;
  row.pred_box = p.box;
  row.pred_speed_mps = p.speed_mps();
  row.pred_range_m = range_m;
  row.pred_velocity_mps = p.velocity_mps;
}

DetectionCsvRow GroundTruthRow(int64_t frame, double time_s, const GroundTruthView& g,
                               double range_m) {
  DetectionCsvRow row;
  row.frame = frame;
  row.time_s = time_s;
  row.range_m = range_m;
  row.gt_id = g.actor;
  row.visible = g.points > 0 ? 1 : 0;
  row.gt_points = g.points;
  row.gt_speed_mps = g.speed_mps();
  row.gt_box = g.box;
  row.gt_velocity_mps = g.velocity_mps;
  return row;
}

// The matched prediction and the pair's errors (METRICS.md: IoU, E_theta, E_v, heading error
// for moving ground truth, velocity-vector error).
void AddPairErrors(const GroundTruthView& g, const core::Obstacle& p, bool moving,
                   double pred_range_m, int64_t age_frames, DetectionCsvRow& row) {
  SetPrediction(p, pred_range_m, age_frames, row);
  row.centre_dist_m = (p.box.centre - g.box.centre).norm();
  row.iou = BevIoU(g.box, p.box);
  row.yaw_err_deg = OrientationErrorDeg(p.box.yaw_rad, g.box.yaw_rad);
  row.speed_err_mps = std::abs(p.speed_mps() - g.speed_mps());
  if (moving) row.heading_err_deg = HeadingErrorDeg(p.box.yaw_rad, g.box.yaw_rad);
  row.velocity_err_mps = (p.velocity_mps - g.velocity_mps).norm();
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
  csv_.Append(CsvHeader(DetectionCsvColumns()));
}

bool DetectionRowSpec::HoldsTruth(double range_m_gt, double speed_mps) const {
  return range_m_gt <= range_m && (!dynamic || speed_mps > kDynamicSpeedMps);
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
  // Track ages (the sAMOTA score): frames each id was handed on within the widest row so far.
  age_.clear();
  for (size_t j : pred_index_) age_.push_back(++frames_per_track_[predictions[j].id]);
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
    DetectionCsvRow csv_row = GroundTruthRow(frame, time_s, g, r_gt);
    const bool moving = g.speed_mps() > kDynamicSpeedMps;
    if (p) AddPairErrors(g, *p, moving, range(p->box), age_[static_cast<size_t>(col)], csv_row);
    for (size_t k = 0; k < specs.size(); ++k) {
      if (!specs[k].HoldsTruth(r_gt, g.speed_mps())) continue;
      RowStats& s = rows_[k];
      ++s.gt_all;
      if (g.points == 0) continue;
      ++s.gt;
      if (!p) continue;
      ++s.tp;
      s.iou_sum += csv_row.iou;
      s.errors.push_back({csv_row.yaw_err_deg, csv_row.speed_err_mps, csv_row.velocity_err_mps,
                          moving ? csv_row.heading_err_deg : NAN});
    }
    WriteRow(csv_row);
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
    DetectionCsvRow csv_row;
    csv_row.frame = frame;
    csv_row.time_s = time_s;
    csv_row.range_m = r_p;
    SetPrediction(p, r_p, age_[static_cast<size_t>(c)], csv_row);
    WriteRow(csv_row);
  }
  // The frame for the tracking figures: the matching's candidates, in its order.
  for (size_t i : gt_index_) {
    const GroundTruthView& g = truth[i];
    const double r_gt = range(g.box);
    uint32_t in_rows = 0;
    for (size_t k = 0; k < specs.size(); ++k) {
      if (specs[k].HoldsTruth(r_gt, g.speed_mps())) in_rows |= uint32_t{1} << k;
    }
    mot_records_.push_back(
        {frames_, time_s, 0, g.actor, g.box.centre.x(), g.box.centre.y(), r_gt, 0, in_rows});
  }
  for (int c = 0; c < cols; ++c) {
    const core::Obstacle& p = predictions[pred_index_[static_cast<size_t>(c)]];
    mot_records_.push_back({frames_, time_s, 1, p.id, p.box.centre.x(), p.box.centre.y(),
                            range(p.box), age_[static_cast<size_t>(c)], 0});
  }
}

void DetectionEvaluator::WriteRow(const DetectionCsvRow& row) {
  csv_row_.clear();
  AppendCsvRow(DetectionCsvColumns(), row, csv_row_);
  csv_.Append(csv_row_);
}

void DetectionEvaluator::UpdateTracking(const std::vector<GroundTruthView>& truth,
                                        const core::Obstacles& predictions) {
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

std::vector<MotFrame> DetectionEvaluator::LoadMotFrames() const {
  std::vector<MotFrame> frames;
  int64_t current = std::numeric_limits<int64_t>::min();
  for (const MotRecord& r : mot_records_.Load()) {
    if (frames.empty() || r.frame != current) {
      frames.emplace_back();
      frames.back().time_s = r.time_s;
      current = r.frame;
    }
    if (r.kind == 0)
      frames.back().truth.push_back({r.id, {r.x, r.y}, r.rows});
    else
      frames.back().predictions.push_back({r.id, {r.x, r.y}, r.range_m, r.age_frames});
  }
  return frames;
}

void DetectionEvaluator::AddWeather(int64_t weather_points, int64_t removed,
                                    int64_t removed_weather) {
  weather_points_ += weather_points;
  filter_removed_ += removed;
  filter_removed_weather_ += removed_weather;
}

nlohmann::ordered_json DetectionEvaluator::ToJson() const {
  using Json = nlohmann::ordered_json;
  Json rows = Json::array();
  Json by_row;
  const auto ratio = [](int64_t a, int64_t b) {
    return b > 0 ? Json(double(a) / double(b)) : Json(nullptr);
  };
  const std::vector<MotRowFigures> mot = EvaluateMot(LoadMotFrames(), DetectionRows(), kGateM);
  const auto num = [](double x) { return std::isnan(x) ? Json(nullptr) : Json(x); };
  const auto per_1000_frames = [&](int64_t n) {
    return frames_ > 0 ? Json(1000.0 * double(n) / double(frames_)) : Json(nullptr);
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
    std::vector<double> yaw_err_deg, speed_err_mps, velocity_err_mps, heading_err_deg;
    for (const RowStats::Errors& e : s.errors.Load()) {
      yaw_err_deg.push_back(e.yaw_err_deg);
      speed_err_mps.push_back(e.speed_err_mps);
      velocity_err_mps.push_back(e.velocity_err_mps);
      if (!std::isnan(e.heading_err_deg)) heading_err_deg.push_back(e.heading_err_deg);
    }
    const Json yaw = MeanStd(yaw_err_deg);
    const Json speed = MeanStd(speed_err_mps);
    row["yaw_err_deg_mean"] = yaw["mean"];
    row["yaw_err_deg_std"] = yaw["std"];
    row["speed_err_mean"] = speed["mean"];
    row["speed_err_std"] = speed["std"];
    const Json heading = MeanStd(heading_err_deg);
    const Json velocity = MeanStd(velocity_err_mps);
    row["heading_err_deg_mean"] = heading["mean"];
    row["heading_err_deg_std"] = heading["std"];
    row["heading_tp"] = heading_err_deg.size();
    row["velocity_err_mean"] = velocity["mean"];
    row["velocity_err_std"] = velocity["std"];
    // CLEAR-MOT, IDF1, sAMOTA / AMOTA (mot_eval.h); FP-dependent figures are null on Dyn. rows.
    const MotRowFigures& f = mot[k];
    const bool fp_known = !spec.dynamic;
    Json t;
    t["score"] = "track_age_frames";
    t["mota"] = num(f.mota);
    t["motp_m"] = num(f.motp_m);
    t["motp_iou"] = row["miou"];
    t["fn"] = f.fn;
    t["idsw"] = f.idsw;
    t["idsw_per_1000_frames"] = per_1000_frames(f.idsw);
    t["idsw_reentries"] = f.idsw_reentries;
    t["idsw_reentries_per_1000_frames"] = per_1000_frames(f.idsw_reentries);
    t["fragmentations"] = f.fragmentations;
    t["fragmentations_per_1000_frames"] = per_1000_frames(f.fragmentations);
    t["idtp"] = fp_known ? Json(f.idtp) : Json(nullptr);
    t["idfp"] = fp_known ? Json(f.idfp) : Json(nullptr);
    t["idfn"] = fp_known ? Json(f.idfn) : Json(nullptr);
    t["idf1"] = num(f.idf1);
    t["samota"] = num(f.samota);
    t["amota"] = num(f.amota);
    t["recall_points"] = fp_known && f.gt > 0 ? Json(f.recall_points) : Json(nullptr);
    row["tracking"] = t;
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
  // Weather false returns (lidar.weather) and the weather filter's point-level precision and
  // recall; the obstacles they become are the rows' false positives.
  Json weather;
  weather["points"] = weather_points_;
  weather["points_per_frame"] =
      frames_ > 0 ? Json(double(weather_points_) / double(frames_)) : Json(nullptr);
  weather["filter_removed"] = filter_removed_;
  weather["filter_removed_weather"] = filter_removed_weather_;
  weather["filter_precision"] = ratio(filter_removed_weather_, filter_removed_);
  weather["filter_recall"] = ratio(filter_removed_weather_, weather_points_);
  return {{"frames", frames_}, {"gate_m", kGateM},     {"rows", rows},
          {"by_row", by_row},  {"tracking", tracking}, {"weather", weather}};
}

}  // namespace jointsim::sim
