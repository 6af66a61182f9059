#pragma once
// The tracking figures of each detection row (METRICS.md "Detection and tracking"): CLEAR-MOT
// (Bernardin & Stiefelhagen 2008: MOTA, MOTP, ID switches, fragmentations), IDF1 (Ristani et
// al. 2016) and sAMOTA / AMOTA (Weng et al., AB3DMOT), all over the run's frames with the same
// per-frame Hungarian matching on BEV centre distance (gate 2 m) the rows use.
//
// Track score for sAMOTA / AMOTA: perception's obstacles carry no confidence, so a prediction's
// score is its track age as the evaluation sees it — the number of frames, up to and including
// this one, in which that track id was a confirmed prediction within the widest row (50 m).

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace jointsim::sim {

struct DetectionRowSpec;

/// One frame as the tracking figures see it: the visible ground truth and the confirmed
/// predictions within the widest row, in the order the frame's matching takes them.
struct MotFrame {
  double time_s = 0.0;
  struct Truth {
    int id = -1;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    uint32_t rows = 0;  ///< bit k: in row k's ground-truth set G
  };
  struct Prediction {
    int id = -1;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double range_m = 0.0;
    int64_t age_frames = 0;  ///< the score (see above)
  };
  std::vector<Truth> truth;
  std::vector<Prediction> predictions;
};

/// One row's tracking figures; the ratios are NaN where undefined (no ground truth, no true
/// positive, or a Dyn. row's false-positive-dependent figures: predictions have no "dynamic"
/// set, so those rows count no false positives — the rows' `fp` is null too).
struct MotRowFigures {
  int64_t gt = 0, tp = 0, fn = 0, fp = 0, idsw = 0, fragmentations = 0;
  /// The ID switches of vehicles last matched more than kMotReentryGapS before: they left the
  /// row (or the sensor's view) and came back, which no tracker without re-identification
  /// bridges. Counted within idsw (CLEAR-MOT's switches are unchanged), reported apart so
  /// that the tracker's own switches (idsw - idsw_reentries) show.
  int64_t idsw_reentries = 0;
  double mota = NAN, motp_m = NAN;
  int64_t idtp = 0, idfp = 0, idfn = 0;
  double idf1 = NAN;
  double samota = NAN, amota = NAN;
  int recall_points = 0;  ///< recall thresholds reached (of 40)
};

inline constexpr int kMotRecallPoints = 40;     ///< r in {1/40, ..., 1} (AB3DMOT)
inline constexpr double kMotReentryGapS = 5.0;  ///< more than 3x the tracker's 1.5 s memory

/// Every row's figures over `frames`.
std::vector<MotRowFigures> EvaluateMot(const std::vector<MotFrame>& frames,
                                       std::span<const DetectionRowSpec> rows, double gate_m);

}  // namespace jointsim::sim
