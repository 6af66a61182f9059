#include "sim/output/report.h"

#include <cstdio>
#include <sstream>

namespace jointsim::sim {
namespace {

std::string Num(const nlohmann::ordered_json& v, int decimals = 2) {
  if (!v.is_number()) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v.get<double>());
  return buf;
}

void DistributionRow(std::ostringstream& md, const char* label, const nlohmann::ordered_json& s,
                     const std::string& unit) {
  md << "| " << label << " | " << s["samples"].get<size_t>() << " | " << Num(s["min_" + unit])
     << " | " << Num(s["p5_" + unit]) << " | " << Num(s["mean_" + unit]) << " | "
     << Num(s["p50_" + unit]) << " | " << Num(s["max_" + unit]) << " |\n";
}

}  // namespace

std::string ReportMarkdown(const nlohmann::ordered_json& m, const nlohmann::ordered_json& timings,
                           const Scenario& scenario, const std::vector<ExpectVerdict>& verdicts) {
  std::ostringstream md;
  md << "# jointsim report: " << m["scenario"].get<std::string>() << "\n\n";
  md << "| | |\n|---|---|\n";
  md << "| town | " << m["town"].get<std::string>() << " |\n";
  md << "| seed | " << m["seed"].get<uint64_t>() << " |\n";
  md << "| simulated | " << Num(m["simulated_s"], 1) << " s (" << m["ticks"].get<int64_t>()
     << " ticks of " << Num(m["dt_s"], 3) << " s) |\n";
  md << "| NPC vehicles | " << m["npc_vehicles"].get<int>() << " |\n";
  md << "| ego | " << m["ego"]["model"].get<std::string>() << ", driver "
     << m["ego"]["driver"].get<std::string>() << " |\n";
  md << "| perception | " << NameOf(scenario.perception.source) << ", latency "
     << scenario.perception.latency_ticks << " ticks |\n";
  md << "| state_hash | `" << m["state_hash"].get<std::string>() << "` |\n";
  if (m.contains("interrupted")) {
    md << "| interrupted | by " << m["interrupted"]["signal"].get<std::string>()
       << " at t = " << Num(m["interrupted"]["at_s"], 2)
       << " s: every figure covers the ticks simulated until then |\n";
  }
  md << "| build | " << timings["build"].get<std::string>() << " |\n\n";

  const auto& c = m["collisions"];
  md << "## Safety\n\n| figure | value |\n|---|---|\n";
  md << "| ego collisions with vehicles | " << c["ego_vehicle"].get<int>() << " |\n";
  md << "| ego collisions with static geometry | " << c["ego_static"].get<int>() << " |\n";
  md << "| NPC–NPC collisions | " << c["npc_npc"].get<int>() << " |\n";
  md << "| NPC–static collisions | " << c["npc_static"].get<int>() << " |\n";
  md << "| least gap to a blocking vehicle (m) | " << Num(m["safety"]["min_gap_m"]) << " |\n";
  md << "| least clearance to any vehicle (m) | " << Num(m["safety"]["min_clearance_m"]) << " |\n";
  if (m.contains("detection")) {
    md << "| ticks blocked by a perceived obstacle only (phantom) | "
       << m["safety"]["phantom_blocking_ticks"].get<int64_t>() << " |\n";
    md << "| ticks truly blocked, perceived free (missed) | "
       << m["safety"]["missed_blocking_ticks"].get<int64_t>() << " |\n";
  }
  md << "| red-light violations | " << m["ego"]["red_light_violations"].get<int>() << " |\n";
  md << "| route | " << m["ego"]["route"]["kind"].get<std::string>() << ", "
     << Num(m["ego"]["route"]["driven_m"], 0) << " m, goals reached "
     << (m["ego"]["route"]["goals_reached"].is_null() ? "–"
                                                      : m["ego"]["route"]["goals_reached"].dump())
     << ", completion " << Num(m["ego"]["route"]["completion_pct"], 1) << " % |\n";
  md << "| min TTC (s) | " << Num(m["ttc"]["min_s"]) << " |\n";
  md << "| min time headway (s) | " << Num(m["time_headway"]["min_s"]) << " |\n\n";

  const auto& t = m["traffic"];
  md << "## Traffic\n\n| figure | value |\n|---|---|\n";
  md << "| NPC mean speed (m/s) | " << Num(t["npc_mean_speed_mps"]) << " |\n";
  md << "| longest stop outside a red light (s) | " << Num(t["max_stopped_outside_red_s"], 1)
     << " |\n";
  md << "| longest stop, red lights included (s) | " << Num(t["max_stopped_any_s"], 1) << " |\n";
  md << "| vehicles stopped > 90 s outside a red light | "
     << t["vehicles_stopped_over_90s"].get<size_t>() << " |\n";
  md << "| ego distance (m) | " << Num(m["ego"]["distance_m"], 1) << " |\n";
  md << "| ego mean speed (m/s) | " << Num(m["ego"]["mean_speed_mps"]) << " |\n\n";

  md << "## Following distance\n\n| series | samples | min | p5 | mean | p50 | max |\n"
        "|---|---|---|---|---|---|---|\n";
  DistributionRow(md, "following distance (m)", m["following_distance"], "m");
  DistributionRow(md, "time headway (s)", m["time_headway"], "s");
  DistributionRow(md, "TTC (s)", m["ttc"], "s");
  md << "\n";

  if (m.contains("detection")) {
    md << "## Lidar perception against ground truth (the paper's Table II layout)\n\n"
          "| range | GT | TP | FP | recall | precision | mIoU | E_θ avg (deg) | E_θ std (deg) | "
          "E_v avg (m/s) | E_v std (m/s) |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : m["detection"]["rows"]) {
      md << "| " << r["name"].get<std::string>() << " | " << r["gt"].get<int64_t>() << " | "
         << r["tp"].get<int64_t>() << " | " << (r["fp"].is_null() ? "–" : r["fp"].dump()) << " | "
         << Num(r["recall"], 3) << " | " << Num(r["precision"], 3) << " | " << Num(r["miou"], 3)
         << " | " << Num(r["yaw_err_deg_mean"]) << " | " << Num(r["yaw_err_deg_std"]) << " | "
         << Num(r["speed_err_mean"]) << " | " << Num(r["speed_err_std"]) << " |\n";
    }
    md << "\nHeading (period 2π, moving vehicles only) and velocity-vector errors:\n\n"
          "| range | moving TP | heading avg (deg) | heading std (deg) | velocity avg (m/s) | "
          "velocity std (m/s) |\n|---|---|---|---|---|---|\n";
    for (const auto& r : m["detection"]["rows"]) {
      md << "| " << r["name"].get<std::string>() << " | " << r["heading_tp"].get<int64_t>() << " | "
         << Num(r["heading_err_deg_mean"]) << " | " << Num(r["heading_err_deg_std"]) << " | "
         << Num(r["velocity_err_mean"]) << " | " << Num(r["velocity_err_std"]) << " |\n";
    }
    const auto& tr = m["detection"]["tracking"];
    md << "\n"
       << m["detection"]["frames"].get<int64_t>()
       << " frames; one Hungarian matching per frame on BEV centre distance (gate 2 m). "
          "Tracking: "
       << tr["id_switches"].get<int64_t>() << " ID switches, "
       << tr["fragmentations"].get<int64_t>() << " fragmentations, " << tr["tracks"].get<size_t>()
       << " tracks, mean lifetime " << Num(tr["mean_track_lifetime_frames"], 1) << " frames.\n\n";
    md << "Tracking per row (CLEAR-MOT, IDF1, sAMOTA / AMOTA over recall 1/40 … 1; score: track "
          "age in frames; Dyn. rows count no false positives, so no MOTA, IDF1 or sAMOTA; "
          "re-entries: the ID switches of vehicles unmatched for more than 5 s, among IDSW):\n\n"
          "| range | MOTA | MOTP (m) | MOTP (IoU) | IDSW | IDSW / 1000 frames | re-entries | "
          "frag. | frag. / 1000 frames | IDF1 | sAMOTA | AMOTA |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : m["detection"]["rows"]) {
      const auto get = [&r](const char* key) {
        return r.contains("tracking") && r["tracking"].contains(key) ? r["tracking"][key]
                                                                     : nlohmann::ordered_json();
      };
      const auto count = [](const nlohmann::ordered_json& v) {
        return v.is_number_integer() ? v.dump() : std::string("–");
      };
      md << "| " << r["name"].get<std::string>() << " | " << Num(get("mota"), 3) << " | "
         << Num(get("motp_m"), 3) << " | " << Num(get("motp_iou"), 3) << " | " << count(get("idsw"))
         << " | " << Num(get("idsw_per_1000_frames"), 1) << " | " << count(get("idsw_reentries"))
         << " | " << count(get("fragmentations")) << " | "
         << Num(get("fragmentations_per_1000_frames"), 1) << " | " << Num(get("idf1"), 3) << " | "
         << Num(get("samota"), 3) << " | " << Num(get("amota"), 3) << " |\n";
    }
    md << "\n";
  }

  md << "## Time per step (ms)\n\n| stage | mean | p50 | p99 | max |\n|---|---|---|---|---|\n";
  for (const auto& [name, s] : timings["stages"].items()) {
    md << "| " << name << " | " << Num(s["mean_ms"], 3) << " | " << Num(s["p50_ms"], 3) << " | "
       << Num(s["p99_ms"], 3) << " | " << Num(s["max_ms"], 3) << " |\n";
  }
  md << "\nReal-time factor: " << Num(timings["real_time_factor"], 1) << " (set-up "
     << Num(timings["setup_s"], 2) << " s, loop " << Num(timings["loop_wall_s"], 2) << " s)\n\n";

  md << "## Expectations\n\n";
  if (verdicts.empty())
    md << "None.\n";
  else {
    md << "| metric | min | max | value | verdict |\n|---|---|---|---|---|\n";
    for (const auto& v : verdicts) {
      md << "| " << v.bound.metric << " | " << (v.bound.min ? Num(*v.bound.min, 3) : "–") << " | "
         << (v.bound.max ? Num(*v.bound.max, 3) : "–") << " | " << v.value << " | "
         << (v.passed ? "pass" : "**FAIL**") << " |\n";
    }
  }
  return md.str();
}

}  // namespace jointsim::sim
