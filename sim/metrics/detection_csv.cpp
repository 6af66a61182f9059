#include "sim/metrics/detection_csv.h"

#include <array>

namespace jointsim::sim {
namespace {

using Row = DetectionCsvRow;
using Column = CsvColumn<Row>;

// Positions to 0.1 mm, headings to 1e-5 rad, sizes to 1 mm; ranges, IoU and errors to 1e-9 so
// scripts/recompute_detection.py reproduces metrics.json to 1e-6.
const std::array<Column, 31> kColumns = {{
    {"frame", [](const Row& r, std::string& o) { AppendInt(o, r.frame); }},
    {"time_s", [](const Row& r, std::string& o) { AppendFixed(o, r.time_s, 2); }},
    {"gt_id", [](const Row& r, std::string& o) { AppendInt(o, r.gt_id, true); }},
    {"range_m", [](const Row& r, std::string& o) { AppendFixed(o, r.range_m, 9); }},
    {"visible", [](const Row& r, std::string& o) { AppendInt(o, r.visible, true); }},
    {"gt_points", [](const Row& r, std::string& o) { AppendInt(o, r.gt_points, true); }},
    {"gt_speed_mps", [](const Row& r, std::string& o) { AppendFixed(o, r.gt_speed_mps, 4); }},
    {"gt_x_m", [](const Row& r, std::string& o) { AppendFixed(o, r.gt_box.centre.x(), 4); }},
    {"gt_y_m", [](const Row& r, std::string& o) { AppendFixed(o, r.gt_box.centre.y(), 4); }},
    {"gt_yaw_rad", [](const Row& r, std::string& o) { AppendFixed(o, r.gt_box.yaw_rad, 5); }},
    {"gt_length_m", [](const Row& r, std::string& o) { AppendFixed(o, r.gt_box.length_m, 3); }},
    {"gt_width_m", [](const Row& r, std::string& o) { AppendFixed(o, r.gt_box.width_m, 3); }},
    {"pred_id", [](const Row& r, std::string& o) { AppendInt(o, r.pred_id, true); }},
    {"pred_x_m", [](const Row& r, std::string& o) { AppendFixed(o, r.pred_box.centre.x(), 4); }},
    {"pred_y_m", [](const Row& r, std::string& o) { AppendFixed(o, r.pred_box.centre.y(), 4); }},
    {"pred_yaw_rad", [](const Row& r, std::string& o) { AppendFixed(o, r.pred_box.yaw_rad, 5); }},
    {"pred_length_m", [](const Row& r, std::string& o) { AppendFixed(o, r.pred_box.length_m, 3); }},
    {"pred_width_m", [](const Row& r, std::string& o) { AppendFixed(o, r.pred_box.width_m, 3); }},
    {"pred_speed_mps", [](const Row& r, std::string& o) { AppendFixed(o, r.pred_speed_mps, 4); }},
    {"iou", [](const Row& r, std::string& o) { AppendFixed(o, r.iou, 9); }},
    {"yaw_err_deg", [](const Row& r, std::string& o) { AppendFixed(o, r.yaw_err_deg, 9); }},
    {"speed_err_mps", [](const Row& r, std::string& o) { AppendFixed(o, r.speed_err_mps, 9); }},
    {"pred_range_m", [](const Row& r, std::string& o) { AppendFixed(o, r.pred_range_m, 9); }},
    {"gt_vx_mps", [](const Row& r, std::string& o) { AppendFixed(o, r.gt_velocity_mps.x(), 6); }},
    {"gt_vy_mps", [](const Row& r, std::string& o) { AppendFixed(o, r.gt_velocity_mps.y(), 6); }},
    {"pred_vx_mps",
     [](const Row& r, std::string& o) { AppendFixed(o, r.pred_velocity_mps.x(), 6); }},
    {"pred_vy_mps",
     [](const Row& r, std::string& o) { AppendFixed(o, r.pred_velocity_mps.y(), 6); }},
    {"heading_err_deg", [](const Row& r, std::string& o) { AppendFixed(o, r.heading_err_deg, 9); }},
    {"velocity_err_mps",
     [](const Row& r, std::string& o) { AppendFixed(o, r.velocity_err_mps, 9); }},
    {"pred_age_frames",
     [](const Row& r, std::string& o) { AppendInt(o, r.pred_age_frames, true); }},
    {"centre_dist_m", [](const Row& r, std::string& o) { AppendFixed(o, r.centre_dist_m, 9); }},
}};

}  // namespace

std::span<const CsvColumn<DetectionCsvRow>> DetectionCsvColumns() { return kColumns; }

}  // namespace jointsim::sim
