// CSV files from one column list: the header and every row have the same cells, absent values
// are empty cells, and the shipped files keep their documented headers.

#include "sim/common/csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/metrics/detection_csv.h"
#include "sim/output/trace.h"

namespace jointsim::sim {
namespace {

size_t Cells(const std::string& line) {
  return static_cast<size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

TEST(Csv, CellsFormatAndEmpty) {
  std::string out;
  AppendFixed(out, 1.23456, 2);
  EXPECT_EQ(out, "1.23");
  out.clear();
  AppendFixed(out, NAN, 4);
  EXPECT_EQ(out, "");
  AppendInt(out, -1, true);
  EXPECT_EQ(out, "");
  AppendInt(out, -1);
  EXPECT_EQ(out, "-1");
  out.clear();
  AppendExact(out, 0.1);
  EXPECT_EQ(std::stod(out), 0.1);
}

TEST(Csv, TraceHeaderAndRowsAgree) {
  const std::string header = CsvHeader(TraceColumns());
  EXPECT_EQ(header,
            "time_s,ego_x_m,ego_y_m,ego_yaw_rad,ego_speed_mps,target_speed_mps,speed_case,"
            "lead_id,lead_speed_mps,following_distance_m,time_headway_s,ttc_s,collision,"
            "blocking_id,phantom_blocking,missed_blocking\n");
  TraceRow free_row;  // no lead: its cells are empty
  free_row.time_s = 0.05;
  free_row.ego_speed_mps = 3.0;
  std::string row;
  AppendCsvRow(TraceColumns(), free_row, row);
  EXPECT_EQ(row, "0.05,0.0000,0.0000,0.00000,3.0000,0.0000,free,,,,,,0,,0,0\n");
  EXPECT_EQ(Cells(row), Cells(header));
}

TEST(Csv, TraceRowFromARecord) {
  TickRecord record;
  record.tick = 9;
  record.dt_s = 0.05;
  VehicleState ego;
  ego.T_world_vehicle = {1.0, 2.0, 0.5};
  ego.speed_mps = 10.0;
  record.vehicles = {ego};
  record.ego.speed_case = EgoCase::kFollowing;
  record.contacts.push_back({0.5, 0, 3, SemanticClass::kNone, 2.0});
  EgoEvaluation e;
  e.lead_actor = 3;
  e.lead_speed_mps = 8.0;
  e.gap_m = 20.0;
  e.time_headway_s = 2.0;
  const TraceRow row = MakeTraceRow(record, e);
  EXPECT_DOUBLE_EQ(row.time_s, 0.5);  // the end of tick 9
  EXPECT_EQ(row.lead_id, 3);
  EXPECT_DOUBLE_EQ(row.following_distance_m, 20.0);
  EXPECT_DOUBLE_EQ(row.time_headway_s, 2.0);
  EXPECT_TRUE(std::isnan(row.ttc_s));
  EXPECT_TRUE(row.collision);
  e.lead_actor = -1;  // not following: no lead cells
  EXPECT_EQ(MakeTraceRow(record, e).lead_id, -1);
  EXPECT_TRUE(std::isnan(MakeTraceRow(record, e).following_distance_m));
}

TEST(Csv, DetectionHeaderAndRowsAgree) {
  const std::string header = CsvHeader(DetectionCsvColumns());
  EXPECT_EQ(header,
            "frame,time_s,gt_id,range_m,visible,gt_points,gt_speed_mps,gt_x_m,gt_y_m,gt_yaw_rad,"
            "gt_length_m,gt_width_m,pred_id,pred_x_m,pred_y_m,pred_yaw_rad,pred_length_m,"
            "pred_width_m,pred_speed_mps,iou,yaw_err_deg,speed_err_mps,pred_range_m,gt_vx_mps,"
            "gt_vy_mps,pred_vx_mps,pred_vy_mps,heading_err_deg,velocity_err_mps,pred_age_frames,"
            "centre_dist_m\n");
  DetectionCsvRow prediction_only;
  prediction_only.frame = 4;
  prediction_only.time_s = 0.2;
  prediction_only.range_m = 12.5;
  prediction_only.pred_id = 7;
  prediction_only.pred_age_frames = 3;
  std::string row;
  AppendCsvRow(DetectionCsvColumns(), prediction_only, row);
  EXPECT_EQ(row, "4,0.20,,12.500000000,,,,,,,,,7,,,,,,,,,,,,,,,,,3,\n");
  EXPECT_EQ(Cells(row), Cells(header));
}

}  // namespace
}  // namespace jointsim::sim
