#include "sim/output/trace.h"

#include <cstdio>

namespace jointsim::sim {

TraceWriter::TraceWriter(int64_t ticks) {
  csv_.reserve(static_cast<size_t>(ticks + 1) * 160);
  csv_ += Header();
}

const char* TraceWriter::Header() {
  return "time_s,ego_x_m,ego_y_m,ego_yaw_rad,ego_speed_mps,target_speed_mps,speed_case,lead_id,"
         "lead_speed_mps,following_distance_m,time_headway_s,ttc_s,collision\n";
}

void TraceWriter::Append(const World& world) {
  const VehicleState& ego = world.vehicles().front();
  const EgoStatus& st = world.ego_status();
  bool collision = false;
  for (const ContactEvent& c : world.new_contacts()) collision = collision || c.actor_a == 0;

  char row[320];
  const auto rest = [&](int n) { return sizeof row - static_cast<size_t>(n); };
  int n =
      std::snprintf(row, sizeof row, "%.2f,%.4f,%.4f,%.5f,%.4f,%.4f,%s,", world.time_s(),
                    ego.T_world_vehicle.x_m, ego.T_world_vehicle.y_m, ego.T_world_vehicle.yaw_rad,
                    ego.speed_mps, st.target_speed_mps, EgoCaseName(st.speed_case));
  if (st.lead_actor >= 0) {
    const double closing = ego.speed_mps - st.lead_speed_mps;
    n += std::snprintf(row + n, rest(n), "%d,%.4f,%.4f,", st.lead_actor, st.lead_speed_mps,
                       st.gap_m);
    n += ego.speed_mps > 1.0 ? std::snprintf(row + n, rest(n), "%.4f,", st.gap_m / ego.speed_mps)
                             : std::snprintf(row + n, rest(n), ",");
    n += closing > 0.1 ? std::snprintf(row + n, rest(n), "%.4f,", st.gap_m / closing)
                       : std::snprintf(row + n, rest(n), ",");
  } else {
    n += std::snprintf(row + n, rest(n), ",,,,,");
  }
  std::snprintf(row + n, rest(n), "%d\n", collision ? 1 : 0);
  csv_ += row;
}

}  // namespace jointsim::sim
