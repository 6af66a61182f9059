#include "sim/output/trace.h"

#include <array>

namespace jointsim::sim {
namespace {

using Column = CsvColumn<TraceRow>;
const std::array<Column, 16> kColumns = {{
    {"time_s", [](const TraceRow& r, std::string& o) { AppendFixed(o, r.time_s, 2); }},
    {"ego_x_m", [](const TraceRow& r, std::string& o) { AppendFixed(o, r.ego_x_m, 4); }},
    {"ego_y_m", [](const TraceRow& r, std::string& o) { AppendFixed(o, r.ego_y_m, 4); }},
    {"ego_yaw_rad", [](const TraceRow& r, std::string& o) { AppendFixed(o, r.ego_yaw_rad, 5); }},
    {"ego_speed_mps",
     [](const TraceRow& r, std::string& o) { AppendFixed(o, r.ego_speed_mps, 4); }},
    {"target_speed_mps",
     [](const TraceRow& r, std::string& o) { AppendFixed(o, r.target_speed_mps, 4); }},
    {"speed_case", [](const TraceRow& r, std::string& o) { o += EgoCaseName(r.speed_case); }},
    {"lead_id", [](const TraceRow& r, std::string& o) { AppendInt(o, r.lead_id, true); }},
    {"lead_speed_mps",
     [](const TraceRow& r, std::string& o) { AppendFixed(o, r.lead_speed_mps, 4); }},
    {"following_distance_m",
     [](const TraceRow& r, std::string& o) { AppendFixed(o, r.following_distance_m, 4); }},
    {"time_headway_s",
     [](const TraceRow& r, std::string& o) { AppendFixed(o, r.time_headway_s, 4); }},
    {"ttc_s", [](const TraceRow& r, std::string& o) { AppendFixed(o, r.ttc_s, 4); }},
    {"collision", [](const TraceRow& r, std::string& o) { AppendInt(o, r.collision ? 1 : 0); }},
    {"blocking_id", [](const TraceRow& r, std::string& o) { AppendInt(o, r.blocking_id, true); }},
    {"phantom_blocking",
     [](const TraceRow& r, std::string& o) { AppendInt(o, r.phantom_blocking ? 1 : 0); }},
    {"missed_blocking",
     [](const TraceRow& r, std::string& o) { AppendInt(o, r.missed_blocking ? 1 : 0); }},
}};

}  // namespace

std::span<const CsvColumn<TraceRow>> TraceColumns() { return kColumns; }

TraceRow MakeTraceRow(const TickRecord& record, const EgoEvaluation& ego) {
  const VehicleState& v = record.vehicles.front();
  TraceRow row;
  row.time_s = static_cast<double>(record.tick + 1) * record.dt_s;
  row.ego_x_m = v.T_world_vehicle.x_m;
  row.ego_y_m = v.T_world_vehicle.y_m;
  row.ego_yaw_rad = v.T_world_vehicle.yaw_rad;
  row.ego_speed_mps = v.speed_mps;
  row.target_speed_mps = record.ego.target_speed_mps;
  row.speed_case = record.ego.speed_case;
  for (const ContactEvent& c : record.contacts) row.collision = row.collision || c.actor_a == 0;
  if (record.planned) row.blocking_id = record.plan.result.path.collision.blocking.id;
  row.phantom_blocking = ego.phantom_blocking;
  row.missed_blocking = ego.missed_blocking;
  if (ego.lead_actor < 0) return row;
  row.lead_id = ego.lead_actor;
  row.lead_speed_mps = ego.lead_speed_mps;
  row.following_distance_m = ego.gap_m;
  row.time_headway_s = ego.time_headway_s;
  row.ttc_s = ego.ttc_s;
  return row;
}

TraceWriter::TraceWriter() { csv_.Append(CsvHeader(TraceColumns())); }

void TraceWriter::Append(const TraceRow& row) {
  row_.clear();
  AppendCsvRow(TraceColumns(), row, row_);
  csv_.Append(row_);
}

void TraceWriter::WriteCsv(std::ostream& out) const { csv_.WriteTo(out); }

}  // namespace jointsim::sim
