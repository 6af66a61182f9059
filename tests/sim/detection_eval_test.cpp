#include "sim/metrics/detection_eval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace jointsim::sim {
namespace {

GroundTruthView Truth(int actor, double x, double y, double speed, int points) {
  return {actor, {{x, y}, 0.0, 4.5, 1.8}, {speed, 0.0}, points};
}
core::Obstacle Prediction(int id, double x, double y, double yaw, double speed) {
  core::Obstacle o;
  o.id = id;
  o.box = {{x, y}, yaw, 4.5, 1.8};
  o.velocity_mps = {speed, 0.0};
  return o;
}

const nlohmann::ordered_json& Row(const nlohmann::ordered_json& j, const std::string& id) {
  return j["by_row"][id];
}

TEST(DetectionEvaluator, MatchMissFalsePositiveAndInvisibleVehicle) {
  DetectionEvaluator eval({0.0, 0.0});
  // 1: seen and matched 0.5 m off with a 3 degree yaw error; 2: seen, missed; 3: no returns
  // (not in G(R), only in recall_all); a prediction 6 m from anything: a false positive.
  const std::vector<GroundTruthView> truth = {
      Truth(1, 10.0, 0.0, 5.0, 120), Truth(2, -12.0, 3.0, 0.0, 40), Truth(3, 18.0, -4.0, 0.0, 0)};
  const double yaw = 3.0 * 3.14159265358979323846 / 180.0;
  const core::Obstacles predictions = {Prediction(7, 10.5, 0.0, yaw, 5.4),
                                       Prediction(8, 0.0, 12.0, 0.0, 0.0)};
  eval.AddFrame(0, 0.0, truth, predictions);
  const auto j = eval.ToJson();
  const auto& r20 = Row(j, "r20");
  EXPECT_EQ(r20["gt"], 2);
  EXPECT_EQ(r20["gt_all"], 3);
  EXPECT_EQ(r20["tp"], 1);
  EXPECT_EQ(r20["fp"], 1);
  EXPECT_NEAR(r20["recall"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(r20["recall_all"].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(r20["precision"].get<double>(), 0.5, 1e-12);
  // IoU of a 4.5 x 1.8 box and the same box shifted 0.5 m and turned 3 degrees: about 0.78.
  EXPECT_GT(r20["miou"].get<double>(), 0.7);
  EXPECT_LT(r20["miou"].get<double>(), 0.9);
  EXPECT_NEAR(r20["yaw_err_deg_mean"].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(r20["speed_err_mean"].get<double>(), 0.4, 1e-9);
  // Dyn. R=20 holds only the moving vehicle, which was found.
  EXPECT_EQ(Row(j, "dyn_r20")["gt"], 1);
  EXPECT_NEAR(Row(j, "dyn_r20")["recall"].get<double>(), 1.0, 1e-12);
  // R=15 holds vehicles 1 and 2 (vehicle 3 is 18.4 m away), the false positive at 12 m.
  EXPECT_EQ(Row(j, "r15")["gt_all"], 2);
  EXPECT_EQ(Row(j, "r15")["fp"], 1);
}

TEST(DetectionEvaluator, GateAndOrientationPeriod) {
  DetectionEvaluator eval({0.0, 0.0});
  // A prediction 2.5 m off is outside the 2 m gate; a box turned by 180 degrees has no
  // orientation error (period pi).
  eval.AddFrame(
      0, 0.0, {Truth(1, 10.0, 0.0, 0.0, 50), Truth(2, 0.0, 10.0, 0.0, 50)},
      {Prediction(5, 12.5, 0.0, 0.0, 0.0), Prediction(6, 0.0, 10.2, 3.14159265358979323846, 0.0)});
  const auto j = eval.ToJson();
  const auto& r20 = Row(j, "r20");
  EXPECT_EQ(r20["tp"], 1);
  EXPECT_EQ(r20["fp"], 1);
  EXPECT_NEAR(r20["yaw_err_deg_mean"].get<double>(), 0.0, 1e-9);
  // detections.csv: a header, two ground-truth rows and the unmatched prediction.
  std::ostringstream out;
  eval.WriteCsv(out);
  const std::string csv = out.str();
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
}

TEST(DetectionEvaluator, HeadingAndVelocityErrors) {
  DetectionEvaluator eval({0.0, 0.0});
  constexpr double kPi = 3.14159265358979323846;
  // 1 moves at 5 m/s along +x; its box is found turned 180 degrees and moving backwards: no
  // orientation or speed error, but heading 180 degrees off and the velocity 10 m/s off.
  // 2 moves at 5 m/s; found turned 10 degrees with its velocity turned as well: heading 10 deg,
  // velocity error 2 * 5 * sin(5 deg). 3 is parked: in the velocity error, not the heading's.
  const std::vector<GroundTruthView> truth = {
      Truth(1, 10.0, 0.0, 5.0, 60), Truth(2, 0.0, 10.0, 5.0, 60), Truth(3, -10.0, 0.0, 0.0, 60)};
  const double turn = 10.0 * kPi / 180.0;
  core::Obstacle backwards = Prediction(4, 10.0, 0.0, kPi, 0.0);
  backwards.velocity_mps = {-5.0, 0.0};
  core::Obstacle turned = Prediction(5, 0.0, 10.0, turn, 0.0);
  turned.velocity_mps = {5.0 * std::cos(turn), 5.0 * std::sin(turn)};
  core::Obstacle parked = Prediction(6, -10.0, 0.0, 0.0, 0.0);
  parked.velocity_mps = {0.3, 0.4};
  eval.AddFrame(0, 0.0, truth, {backwards, turned, parked});
  const auto j = eval.ToJson();
  const auto& r20 = Row(j, "r20");
  EXPECT_EQ(r20["tp"], 3);
  EXPECT_EQ(r20["heading_tp"], 2);
  EXPECT_NEAR(r20["yaw_err_deg_mean"].get<double>(), 10.0 / 3.0, 1e-9);
  EXPECT_NEAR(r20["heading_err_deg_mean"].get<double>(), (180.0 + 10.0) / 2.0, 1e-9);
  EXPECT_NEAR(r20["heading_err_deg_std"].get<double>(), 85.0, 1e-9);
  const double v_turned = 10.0 * std::sin(turn / 2.0);
  EXPECT_NEAR(r20["velocity_err_mean"].get<double>(), (10.0 + v_turned + 0.5) / 3.0, 1e-9);
  EXPECT_NEAR(r20["speed_err_mean"].get<double>(), 0.5 / 3.0, 1e-9);
  // The dynamic row holds only the two moving vehicles.
  EXPECT_EQ(Row(j, "dyn_r20")["heading_tp"], 2);
  EXPECT_NEAR(Row(j, "dyn_r20")["velocity_err_mean"].get<double>(), (10.0 + v_turned) / 2.0, 1e-9);
}

TEST(DetectionEvaluator, IdSwitchesAndFragmentations) {
  DetectionEvaluator eval({0.0, 0.0});
  const std::vector<GroundTruthView> truth = {Truth(1, 10.0, 0.0, 0.0, 80)};
  // Frames: matched to track 4, to 4, missed, to 4 again (a fragmentation), then to 9 (a switch).
  eval.AddFrame(0, 0.00, truth, {Prediction(4, 10.1, 0.0, 0.0, 0.0)});
  eval.AddFrame(1, 0.05, truth, {Prediction(4, 10.1, 0.0, 0.0, 0.0)});
  eval.AddFrame(2, 0.10, truth, {});
  eval.AddFrame(3, 0.15, truth, {Prediction(4, 10.1, 0.0, 0.0, 0.0)});
  eval.AddFrame(4, 0.20, truth, {Prediction(9, 10.1, 0.0, 0.0, 0.0)});
  const auto j = eval.ToJson();
  EXPECT_EQ(j["tracking"]["id_switches"], 1);
  EXPECT_EQ(j["tracking"]["fragmentations"], 1);
  EXPECT_EQ(j["tracking"]["tracks"], 2);
  EXPECT_NEAR(j["tracking"]["mean_track_lifetime_frames"].get<double>(), 2.0,
              1e-12);  // (3 + 1) / 2
}

// The tracking figures of a row (METRICS.md "CLEAR-MOT", "IDF1", "sAMOTA / AMOTA").
const nlohmann::ordered_json& Mot(const nlohmann::ordered_json& j, const std::string& id) {
  return j["by_row"][id]["tracking"];
}
double D(const nlohmann::ordered_json& v) { return v.get<double>(); }

TEST(DetectionEvaluatorMot, PerfectTrackerScoresOne) {
  DetectionEvaluator eval({0.0, 0.0});
  // Two parked vehicles tracked by 4 and 5 for 20 frames, 0.1 m and 0.2 m off.
  const std::vector<GroundTruthView> truth = {Truth(1, 10.0, 0.0, 0.0, 80),
                                              Truth(2, 0.0, 10.0, 0.0, 80)};
  for (int f = 0; f < 20; ++f) {
    eval.AddFrame(f, 0.1 * f, truth,
                  {Prediction(4, 10.1, 0.0, 0.0, 0.0), Prediction(5, 0.0, 10.2, 0.0, 0.0)});
  }
  const auto j = eval.ToJson();
  const auto& t = Mot(j, "r20");
  EXPECT_EQ(t["score"], "track_age_frames");
  EXPECT_NEAR(D(t["mota"]), 1.0, 1e-12);
  EXPECT_NEAR(D(t["motp_m"]), 0.15, 1e-9);  // (0.1 + 0.2) / 2
  EXPECT_NEAR(D(t["motp_iou"]), D(j["by_row"]["r20"]["miou"]), 1e-12);
  EXPECT_EQ(t["idsw"], 0);
  EXPECT_EQ(t["fragmentations"], 0);
  EXPECT_EQ(t["idtp"], 40);
  EXPECT_EQ(t["idfp"], 0);
  EXPECT_EQ(t["idfn"], 0);
  EXPECT_NEAR(D(t["idf1"]), 1.0, 1e-12);
  // |G| = 40: target recall k/40 takes the k-th highest score (ages 20, 20, 19, 19, ...); the
  // kept predictions are all true positives and reach at least that recall: every sMOTA_r = 1.
  EXPECT_EQ(t["recall_points"], 40);
  EXPECT_NEAR(D(t["samota"]), 1.0, 1e-12);
  // MOTA_r = TP_r / 40 with TP_r = 2 ceil(k / 2): AMOTA = 2 (2 + 4 + ... + 40) / 1600 = 0.525.
  EXPECT_NEAR(D(t["amota"]), 0.525, 1e-12);
  // A Dyn. row holds no parked vehicle: no figure, and no false-positive-dependent one.
  EXPECT_TRUE(Mot(j, "dyn_r20")["mota"].is_null());
  EXPECT_TRUE(Mot(j, "dyn_r20")["motp_m"].is_null());
}

TEST(DetectionEvaluatorMot, ASwitchAfterTheVehicleWasAwayIsAReentry) {
  // Track 4 follows the vehicle for 1 s; the vehicle is gone (out of the frame's ground truth)
  // for 5 s or 6 s, then track 9 follows it. Both are ID switches; only the one after more
  // than 5 s since the last match (kMotReentryGapS) is a re-entry.
  for (const double away_s : {5.0, 6.0}) {
    DetectionEvaluator eval({0.0, 0.0});
    const std::vector<GroundTruthView> truth = {Truth(1, 10.0, 0.0, 5.0, 80)};
    int64_t frame = 0;
    for (int f = 0; f < 20; ++f, ++frame)
      eval.AddFrame(frame, 0.05 * frame, truth, {Prediction(4, 10.3, 0.0, 0.0, 5.0)});
    const int away = static_cast<int>(std::lround(away_s / 0.05)) - 1;  // frames unseen
    for (int f = 0; f < away; ++f, ++frame) eval.AddFrame(frame, 0.05 * frame, {}, {});
    for (int f = 0; f < 20; ++f, ++frame)
      eval.AddFrame(frame, 0.05 * frame, truth, {Prediction(9, 10.3, 0.0, 0.0, 5.0)});
    const auto j = eval.ToJson();
    const auto& t = Mot(j, "r20");
    EXPECT_EQ(t["idsw"], 1) << away_s;
    EXPECT_EQ(t["idsw_reentries"], away_s > 5.5 ? 1 : 0) << away_s;
    EXPECT_EQ(t["fragmentations"], 0) << away_s;  // absent, not missed: no fragmentation
  }
}

TEST(DetectionEvaluatorMot, OneIdSwitchInTheMiddle) {
  DetectionEvaluator eval({0.0, 0.0});
  // One vehicle moving at 5 m/s, followed by track 4 for frames 0-4 and by track 9 for 5-9.
  const std::vector<GroundTruthView> truth = {Truth(1, 10.0, 0.0, 5.0, 80)};
  for (int f = 0; f < 10; ++f)
    eval.AddFrame(f, 0.1 * f, truth, {Prediction(f < 5 ? 4 : 9, 10.3, 0.0, 0.0, 5.0)});
  const auto j = eval.ToJson();
  const auto& t = Mot(j, "r20");
  // |G| = 10, TP = 10, FN = FP = 0, IDSW = 1: MOTA = 1 - 1/10 = 0.9.
  EXPECT_EQ(t["idsw"], 1);
  EXPECT_NEAR(D(t["idsw_per_1000_frames"]), 100.0, 1e-9);  // 1 in 10 frames
  EXPECT_EQ(t["idsw_reentries"], 0);  // the vehicle was matched the frame before
  EXPECT_EQ(t["fragmentations"], 0);
  EXPECT_NEAR(D(t["mota"]), 0.9, 1e-12);
  EXPECT_NEAR(D(t["motp_m"]), 0.3, 1e-9);
  // Ristani: (1, 4) and (1, 9) share 5 frames each; one of them is assigned: IDTP = 5,
  // IDFN = 10 - 5, IDFP = 10 - 5, IDF1 = 2*5 / (2*5 + 5 + 5) = 0.5.
  EXPECT_EQ(t["idtp"], 5);
  EXPECT_EQ(t["idfn"], 5);
  EXPECT_EQ(t["idfp"], 5);
  EXPECT_NEAR(D(t["idf1"]), 0.5, 1e-12);
  // The Dyn. row counts the switch too; it has no false positives, so no MOTA or IDF1.
  const auto& dyn = Mot(j, "dyn_r20");
  EXPECT_EQ(dyn["idsw"], 1);
  EXPECT_NEAR(D(dyn["motp_m"]), 0.3, 1e-9);
  EXPECT_TRUE(dyn["mota"].is_null());
  EXPECT_TRUE(dyn["idf1"].is_null());
  EXPECT_TRUE(dyn["samota"].is_null());
}

TEST(DetectionEvaluatorMot, MissesAndFalsePositives) {
  DetectionEvaluator eval({0.0, 0.0});
  const std::vector<GroundTruthView> truth = {Truth(1, 10.0, 0.0, 0.0, 80),
                                              Truth(2, 0.0, 12.0, 0.0, 80)};
  const core::Obstacle a = Prediction(4, 10.2, 0.0, 0.0, 0.0);
  const core::Obstacle b = Prediction(5, 0.0, 12.4, 0.0, 0.0);
  const core::Obstacle ghost = Prediction(6, -14.0, 0.0, 0.0, 0.0);
  const core::Obstacle ghost2 = Prediction(7, 0.0, -8.0, 0.0, 0.0);
  eval.AddFrame(0, 0.0, truth, {a, b});
  eval.AddFrame(1, 0.1, truth, {a, ghost});          // 2 missed, a false positive
  eval.AddFrame(2, 0.2, truth, {a, b});              // 2 found again: a fragmentation
  eval.AddFrame(3, 0.3, truth, {b, ghost, ghost2});  // 1 missed, two false positives
  const auto j = eval.ToJson();
  for (const char* row : {"r20", "r15"}) {
    const auto& t = Mot(j, row);
    // |G| = 8, TP = 6, FN = 2, FP = 3, IDSW = 0: MOTA = 1 - (2 + 3 + 0) / 8 = 0.375.
    EXPECT_EQ(j["by_row"][row]["tp"], 6);
    EXPECT_EQ(j["by_row"][row]["fp"], 3);
    EXPECT_EQ(t["fn"], 2);
    EXPECT_NEAR(D(t["mota"]), 0.375, 1e-12) << row;
    EXPECT_NEAR(D(t["motp_m"]), (3 * 0.2 + 3 * 0.4) / 6.0, 1e-9);
    EXPECT_EQ(t["fragmentations"], 1);
    // IDTP = 3 (1, 4) + 3 (2, 5); track frames = TP + FP = 9: IDFN = 2, IDFP = 3,
    // IDF1 = 12 / (12 + 3 + 2) = 12/17.
    EXPECT_EQ(t["idtp"], 6);
    EXPECT_EQ(t["idfp"], 3);
    EXPECT_EQ(t["idfn"], 2);
    EXPECT_NEAR(D(t["idf1"]), 12.0 / 17.0, 1e-12);
  }
  EXPECT_NEAR(D(Mot(j, "r20")["fragmentations_per_1000_frames"]), 250.0, 1e-9);
}

TEST(DetectionEvaluatorMot, ScaledAmotaByHand) {
  DetectionEvaluator eval({0.0, 0.0});
  // One vehicle tracked by 4 in all 40 frames (ages 1..40) and a ghost track 8 in the last 20
  // (ages 1..20). |G| = 40; target recall k/40 takes threshold 41 - k, which keeps k frames of
  // track 4 (FN = 40 - k = (1 - r) |G|) and max(0, k - 20) frames of the ghost:
  //   sMOTA_k = 1 - max(0, k - 20) / k,  MOTA_k = (k - max(0, k - 20)) / 40,
  //   sAMOTA = (20 + 20 (H_40 - H_20)) / 40 = 0.5 + 0.5 * 0.680803... = 0.840401...,
  //   AMOTA = (1 + ... + 20 + 20 * 20) / 1600 = 610 / 1600 = 0.38125.
  const std::vector<GroundTruthView> truth = {Truth(1, 10.0, 0.0, 0.0, 80)};
  for (int f = 0; f < 40; ++f) {
    core::Obstacles predictions = {Prediction(4, 10.1, 0.0, 0.0, 0.0)};
    if (f >= 20) predictions.push_back(Prediction(8, -10.0, 5.0, 0.0, 0.0));
    eval.AddFrame(f, 0.1 * f, truth, predictions);
  }
  const auto t = Mot(eval.ToJson(), "r20");
  double harmonic = 0.0;  // H_40 - H_20
  for (int k = 21; k <= 40; ++k) harmonic += 1.0 / k;
  EXPECT_NEAR(harmonic, 0.680803, 1e-6);
  EXPECT_NEAR(D(t["mota"]), 0.5, 1e-12);  // 1 - 20 FP / 40
  EXPECT_EQ(t["recall_points"], 40);
  EXPECT_NEAR(D(t["samota"]), 0.5 + 0.5 * harmonic, 1e-12);
  EXPECT_NEAR(D(t["samota"]), 0.840401, 1e-6);
  EXPECT_NEAR(D(t["amota"]), 0.38125, 1e-12);
}

TEST(DetectionEvaluatorMot, IdentityCountsFramesWithinTheGateNotOnlyMatches) {
  DetectionEvaluator eval({0.0, 0.0});
  // Vehicle 1 at x = 10; track 4 on it (0.1 m) in frames 0-2; track 5 1 m off in frames 0-4,
  // matched only in 3-4 when 4 is gone (a false positive in 0-2, an ID switch at 3).
  // Ristani counts a pair's frames within the gate: (1,4) 3, (1,5) 5 (matched only: 2), so
  // the assignment takes (1,5): IDTP = 5, IDFN = 5 - 5 = 0, IDFP = (5 TP + 3 FP) - 5 = 3,
  // IDF1 = 10 / 13. MOTA = 1 - (0 + 3 + 1) / 5 = 0.2.
  const std::vector<GroundTruthView> truth = {Truth(1, 10.0, 0.0, 0.0, 80)};
  for (int f = 0; f < 5; ++f) {
    core::Obstacles predictions = {Prediction(5, 11.0, 0.0, 0.0, 0.0)};
    if (f < 3) predictions.push_back(Prediction(4, 10.1, 0.0, 0.0, 0.0));
    eval.AddFrame(f, 0.1 * f, truth, predictions);
  }
  const auto t = Mot(eval.ToJson(), "r20");
  EXPECT_EQ(t["idsw"], 1);
  EXPECT_EQ(t["idtp"], 5);
  EXPECT_EQ(t["idfn"], 0);
  EXPECT_EQ(t["idfp"], 3);
  EXPECT_NEAR(D(t["idf1"]), 10.0 / 13.0, 1e-12);
  EXPECT_NEAR(D(t["mota"]), 0.2, 1e-12);
}

}  // namespace
}  // namespace jointsim::sim
