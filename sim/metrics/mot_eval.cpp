#include "sim/metrics/mot_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "perception/hungarian.h"
#include "sim/metrics/detection_eval.h"

namespace jointsim::sim {
namespace {

constexpr double kForbidden = 1e9;
constexpr int64_t kKeepAll = std::numeric_limits<int64_t>::min();

// One row's counts at one score threshold.
struct Counts {
  int64_t gt = 0, tp = 0, fp = 0, idsw = 0, idsw_reentries = 0, fragmentations = 0;
  double dist_sum = 0.0;
};

// Ristani's identity counts of one row: frames each (ground truth, track) pair was within the
// gate while both were present in the row, and the frames of each side.
struct IdentityCounts {
  std::map<std::pair<int, int>, int64_t> pair_frames;
  int64_t gt_frames = 0, track_frames = 0;
};

// Last matched track id of a ground-truth vehicle in a row, and whether it was matched the last
// frame it was in the row's G (CLEAR-MOT ID switches and fragmentations).
struct IdState {
  int last_id = -1;
  bool matched_last = false;
  double last_matched_s = 0.0;
};

class Pass {
 public:
  Pass(std::span<const DetectionRowSpec> rows, double gate_m) : rows_(rows), gate_m_(gate_m) {}

  /// Counts every row over `frames` keeping the predictions whose score is at least min_age;
  /// tp_scores / identity (optional) collect each row's true-positive scores and identity counts.
  std::vector<Counts> Run(const std::vector<MotFrame>& frames, int64_t min_age,
                          std::vector<std::vector<int64_t>>* tp_scores,
                          std::vector<IdentityCounts>* identity) {
    std::vector<Counts> counts(rows_.size());
    std::vector<std::map<int, IdState>> state(rows_.size());
    for (const MotFrame& f : frames) {
      Match(f, min_age);
      for (size_t k = 0; k < rows_.size(); ++k) {
        const uint32_t bit = uint32_t{1} << k;
        Counts& c = counts[k];
        for (size_t r = 0; r < f.truth.size(); ++r) {
          const MotFrame::Truth& t = f.truth[r];
          if (!(t.rows & bit)) continue;
          ++c.gt;
          IdState& s = state[k][t.id];
          const int p = truth_to_pred_[r];
          if (p < 0) {
            s.matched_last = false;
            continue;
          }
          const MotFrame::Prediction& pred = f.predictions[static_cast<size_t>(p)];
          ++c.tp;
          c.dist_sum += (t.centre - pred.centre).norm();
          if (tp_scores) (*tp_scores)[k].push_back(pred.age_frames);
          if (s.last_id >= 0 && pred.id != s.last_id) {
            ++c.idsw;
            // A millisecond's margin: frame times are a tick's multiples, and detections.csv
            // (which recompute_detection.py reads) rounds them to 0.01 s.
            if (f.time_s - s.last_matched_s > kMotReentryGapS + 1e-3) ++c.idsw_reentries;
          }
          if (s.last_id >= 0 && !s.matched_last) ++c.fragmentations;
          s.last_id = pred.id;
          s.matched_last = true;
          s.last_matched_s = f.time_s;
        }
        for (size_t p = 0; p < f.predictions.size(); ++p) {
          const MotFrame::Prediction& pred = f.predictions[p];
          if (pred.age_frames < min_age) continue;
          // In the row: a true positive of it, or (not a Dyn. row) within its range.
          const int r = pred_to_truth_[p];
          const bool tp_here = r >= 0 && (f.truth[static_cast<size_t>(r)].rows & bit);
          const bool in_range = !rows_[k].dynamic && pred.range_m <= rows_[k].range_m;
          if (!tp_here && in_range) ++c.fp;
          if (!identity || !(tp_here || in_range)) continue;
          IdentityCounts& id = (*identity)[k];
          ++id.track_frames;
          for (const MotFrame::Truth& t : f.truth) {
            if ((t.rows & bit) && (t.centre - pred.centre).norm() < gate_m_)
              ++id.pair_frames[{t.id, pred.id}];
          }
        }
        if (identity) (*identity)[k].gt_frames = c.gt;
      }
    }
    return counts;
  }

 private:
  // The frame's Hungarian matching of the ground truth and the kept predictions on centre
  // distance, gated (as DetectionEvaluator::AddFrame matches).
  void Match(const MotFrame& f, int64_t min_age) {
    kept_.clear();
    for (size_t p = 0; p < f.predictions.size(); ++p) {
      if (f.predictions[p].age_frames >= min_age) kept_.push_back(static_cast<int>(p));
    }
    const int rows = static_cast<int>(f.truth.size());
    const int cols = static_cast<int>(kept_.size());
    cost_.assign(static_cast<size_t>(rows) * static_cast<size_t>(cols), 0.0);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const double d = (f.truth[static_cast<size_t>(r)].centre -
                          f.predictions[static_cast<size_t>(kept_[static_cast<size_t>(c)])].centre)
                             .norm();
        cost_[static_cast<size_t>(r * cols + c)] = d < gate_m_ ? d : kForbidden;
      }
    }
    perception::SolveAssignment(cost_, rows, cols, kForbidden, workspace_, match_);
    truth_to_pred_.assign(static_cast<size_t>(rows), -1);
    pred_to_truth_.assign(f.predictions.size(), -1);
    for (int r = 0; r < rows; ++r) {
      const int c = match_[static_cast<size_t>(r)];
      if (c < 0) continue;
      const int p = kept_[static_cast<size_t>(c)];
      truth_to_pred_[static_cast<size_t>(r)] = p;
      pred_to_truth_[static_cast<size_t>(p)] = r;
    }
  }

  std::span<const DetectionRowSpec> rows_;
  double gate_m_;
  std::vector<int> kept_, match_, truth_to_pred_, pred_to_truth_;
  std::vector<double> cost_;
  perception::HungarianWorkspace workspace_;
};

// IDTP of the one-to-one assignment of ground-truth ids to track ids that maximises it
// (Ristani et al. 2016), solved as a minimum-cost assignment on -frames.
int64_t BestIdentityTruePositives(const IdentityCounts& id) {
  std::map<int, int> gt_col, track_col;
  for (const auto& [pair, frames] : id.pair_frames) {
    gt_col.emplace(pair.first, 0);
    track_col.emplace(pair.second, 0);
  }
  int n = 0;
  for (auto& [gt, index] : gt_col) index = n++;
  int m = 0;
  for (auto& [track, index] : track_col) index = m++;
  std::vector<double> cost(static_cast<size_t>(n) * static_cast<size_t>(m), 0.0);
  for (const auto& [pair, frames] : id.pair_frames) {
    cost[static_cast<size_t>(gt_col[pair.first]) * static_cast<size_t>(m) +
         static_cast<size_t>(track_col[pair.second])] = -static_cast<double>(frames);
  }
  perception::HungarianWorkspace workspace;
  std::vector<int> match;
  perception::SolveAssignment(cost, n, m, 0.5, workspace, match);
  int64_t idtp = 0;
  for (int r = 0; r < n; ++r) {
    const int c = match[static_cast<size_t>(r)];
    if (c >= 0) idtp += static_cast<int64_t>(-cost[static_cast<size_t>(r * m + c)]);
  }
  return idtp;
}

// AB3DMOT's score thresholds: the true positives' scores in decreasing order; for the target
// recalls k/40, k = 1..40, in turn, the first score whose recall (i+1)/|G| is at least as close
// to the target as the next score's would be (or the last score). At most one per target, so
// fewer than 40 when the recall never reaches 1; returns (threshold, target recall).
std::vector<std::pair<int64_t, double>> RecallThresholds(std::vector<int64_t> scores, int64_t gt) {
  std::sort(scores.begin(), scores.end(), std::greater<>());
  std::vector<std::pair<int64_t, double>> thresholds;
  const double g = static_cast<double>(gt);
  int k = 1;
  for (size_t i = 0; i < scores.size() && k <= kMotRecallPoints; ++i) {
    const double target = double(k) / double(kMotRecallPoints);
    const double recall = double(i + 1) / g, next = double(i + 2) / g;
    if (i + 1 < scores.size() && next - target < target - recall) continue;
    thresholds.emplace_back(scores[i], target);
    ++k;
  }
  return thresholds;
}

}  // namespace

std::vector<MotRowFigures> EvaluateMot(const std::vector<MotFrame>& frames,
                                       std::span<const DetectionRowSpec> rows, double gate_m) {
  Pass pass(rows, gate_m);
  std::vector<std::vector<int64_t>> tp_scores(rows.size());
  std::vector<IdentityCounts> identity(rows.size());
  const std::vector<Counts> base = pass.Run(frames, kKeepAll, &tp_scores, &identity);

  // sAMOTA / AMOTA: one pass per distinct threshold serves every row that uses it.
  std::vector<std::vector<std::pair<int64_t, double>>> thresholds(rows.size());
  std::set<int64_t> distinct;
  for (size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].dynamic || base[k].gt == 0) continue;
    thresholds[k] = RecallThresholds(tp_scores[k], base[k].gt);
    for (const auto& [score, recall] : thresholds[k]) distinct.insert(score);
  }
  std::map<int64_t, std::vector<Counts>> at_threshold;
  for (int64_t score : distinct) at_threshold[score] = pass.Run(frames, score, nullptr, nullptr);

  std::vector<MotRowFigures> out(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    const Counts& c = base[k];
    MotRowFigures& f = out[k];
    f.gt = c.gt;
    f.tp = c.tp;
    f.fn = c.gt - c.tp;
    f.fp = c.fp;
    f.idsw = c.idsw;
    f.idsw_reentries = c.idsw_reentries;
    f.fragmentations = c.fragmentations;
    if (c.tp > 0) f.motp_m = c.dist_sum / double(c.tp);
    if (rows[k].dynamic || c.gt == 0) continue;
    const double g = double(c.gt);
    f.mota = 1.0 - double(f.fn + f.fp + f.idsw) / g;
    f.idtp = BestIdentityTruePositives(identity[k]);
    f.idfn = identity[k].gt_frames - f.idtp;
    f.idfp = identity[k].track_frames - f.idtp;
    const int64_t id_denominator = 2 * f.idtp + f.idfp + f.idfn;
    if (id_denominator > 0) f.idf1 = 2.0 * double(f.idtp) / double(id_denominator);
    double smota_sum = 0.0, mota_sum = 0.0;
    for (const auto& [score, r] : thresholds[k]) {
      const Counts& t = at_threshold[score][k];
      const double errors = double((t.gt - t.tp) + t.fp + t.idsw);
      smota_sum += std::clamp(1.0 - (errors - (1.0 - r) * g) / (r * g), 0.0, 1.0);
      mota_sum += 1.0 - errors / g;
    }
    // Unreached recall points count 0, as AB3DMOT divides by the number of points regardless.
    f.samota = smota_sum / double(kMotRecallPoints);
    f.amota = mota_sum / double(kMotRecallPoints);
    f.recall_points = static_cast<int>(thresholds[k].size());
  }
  return out;
}

}  // namespace jointsim::sim
