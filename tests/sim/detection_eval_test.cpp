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

}  // namespace
}  // namespace jointsim::sim
