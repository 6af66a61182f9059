// OpenDRIVE signals into the Town's traffic lights: each dynamic signal of type 1000001 stands
// at the stop line of the approach it belongs to (the road end next to it that meets a
// junction); the signals of one controller switch together as one phase, controllers take
// their turn in the junction's order; approaches without a controlled signal get a phase each.

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "sim/town/opendrive/odr_build.h"

namespace jointsim::sim::opendrive {
namespace {

using Eigen::Vector2d;

/// An approach: the end of a road (index, at its start?) where lanes arrive at a junction.
using Approach = std::pair<int, bool>;

/// The approach of every incoming Town lane (the road end its last piece leaves by).
std::map<int, Approach> ApproachOfLane(const OdrBuild& b) {
  std::map<int, std::pair<int, Approach>> last;  // lane -> (chain index, approach)
  for (const Piece& p : b.pieces) {
    if (!p.alive || p.town_lane < 0) continue;
    const Lane& lane = b.town->lane(p.town_lane);
    if (lane.kind != LaneKind::kRoad || lane.junction_id < 0) continue;
    const auto it = last.find(p.town_lane);
    if (it == last.end() || it->second.first < p.chain_index)
      last[p.town_lane] = {p.chain_index, {p.road, !p.travels_along_s()}};
  }
  std::map<int, Approach> out;
  for (const auto& [lane, entry] : last) out[lane] = entry.second;
  return out;
}

/// The approaches a signal controls: the nearer end of its road that meets a junction, or for
/// a signal inside a junction, the approaches feeding the connecting road's lanes.
std::vector<Approach> ApproachesOf(const OdrBuild& b, int road_index, const Signal& signal,
                                   const std::map<int, Approach>& approach_of_lane) {
  const Road& road = b.map->roads[road_index];
  if (road.in_junction()) {
    std::set<Approach> found;
    for (const Piece& p : b.pieces) {
      if (!p.alive || p.road != road_index) continue;
      for (int pred : b.town->lane(p.town_lane).predecessors) {
        const auto it = approach_of_lane.find(pred);
        if (it != approach_of_lane.end()) found.insert(it->second);
      }
    }
    return {found.begin(), found.end()};
  }
  const bool start_ok = road.predecessor && road.predecessor->to_junction;
  const bool end_ok = road.successor && road.successor->to_junction;
  if (!start_ok && !end_ok) return {};
  bool at_start = start_ok;
  if (start_ok && end_ok) {
    const double to_start = signal.s, to_end = road.length_m - signal.s;
    at_start = std::abs(to_start - to_end) < 1e-6 ? signal.orientation != "+" : to_start < to_end;
  }
  return {{road_index, at_start}};
}

const Controller* ControllerOf(const Map& map, const std::string& signal_id) {
  for (const Controller& c : map.controllers) {
    if (std::find(c.signal_ids.begin(), c.signal_ids.end(), signal_id) != c.signal_ids.end())
      return &c;
  }
  return nullptr;
}

/// The order controllers take their turns at a junction: the junction's own list, then any
/// other controller of its signals by (sequence, id).
std::vector<std::string> ControllerOrder(const Map& map, const JunctionRecord* junction,
                                         const std::set<std::string>& used) {
  std::vector<std::string> order;
  if (junction) {
    for (const std::string& id : junction->controllers) {
      if (used.count(id)) order.push_back(id);
    }
  }
  std::vector<const Controller*> rest;
  for (const Controller& c : map.controllers) {
    if (used.count(c.id) && std::find(order.begin(), order.end(), c.id) == order.end())
      rest.push_back(&c);
  }
  std::stable_sort(rest.begin(), rest.end(), [](const Controller* a, const Controller* b) {
    return a->sequence < b->sequence;
  });
  for (const Controller* c : rest) order.push_back(c->id);
  return order;
}

}  // namespace

void AddOdrTrafficLights(OdrBuild* b) {
  const Map& map = *b->map;
  Town& town = *b->town;
  const std::map<int, Approach> approach_of_lane = ApproachOfLane(*b);
  // Per Town junction: its approaches with their incoming lanes, and signals by approach.
  std::map<int, std::map<Approach, std::vector<int>>> lanes_at;
  for (const auto& [lane, approach] : approach_of_lane)
    lanes_at[town.lane(lane).junction_id][approach].push_back(lane);
  std::map<int, std::map<Approach, std::vector<const Signal*>>> signals_at;
  for (size_t r = 0; r < map.roads.size(); ++r) {
    for (const Signal& signal : map.roads[r].signals) {
      if (!signal.dynamic || signal.type != "1000001") continue;
      bool used = false;
      for (const Approach& approach :
           ApproachesOf(*b, static_cast<int>(r), signal, approach_of_lane)) {
        for (const auto& [junction, approaches] : lanes_at) {
          if (!approaches.count(approach)) continue;
          signals_at[junction][approach].push_back(&signal);
          used = true;
        }
      }
      if (!used) {
        b->Warn(signal.line, "signal " + signal.id + " on road " + map.roads[r].id +
                                 " controls no lane that enters a junction (ignored)");
      }
    }
  }
  const TownConfig& config = *b->config;
  for (const auto& [junction_id, by_approach] : signals_at) {
    Junction& junction = town.junction(junction_id);
    const auto& approaches = lanes_at[junction_id];
    // Which controller each approach follows (its first signal's that has one).
    std::map<Approach, std::string> controller_of;
    std::set<std::string> used;
    for (const auto& [approach, signals] : by_approach) {
      for (const Signal* s : signals) {
        if (const Controller* c = ControllerOf(map, s->id)) {
          controller_of.emplace(approach, c->id);
          used.insert(c->id);
          break;
        }
      }
    }
    const JunctionRecord* odr_junction = nullptr;
    for (size_t j = 0; j < b->town_junction_of.size(); ++j) {
      if (b->town_junction_of[j] == junction_id) odr_junction = &map.junctions[j];
    }
    TrafficLight light;
    light.junction_id = junction_id;
    light.green_s = config.lights.green_s;
    light.yellow_s = config.lights.yellow_s;
    light.all_red_s = config.lights.all_red_s;
    std::set<Approach> placed;
    for (const std::string& controller : ControllerOrder(map, odr_junction, used)) {
      std::vector<int> phase;
      for (const auto& [approach, id] : controller_of) {
        if (id != controller || placed.count(approach)) continue;
        placed.insert(approach);
        phase.insert(phase.end(), approaches.at(approach).begin(), approaches.at(approach).end());
      }
      std::sort(phase.begin(), phase.end());
      if (!phase.empty()) light.phases.push_back(std::move(phase));
    }
    // Every other approach: a phase of its own, counter-clockwise by bearing.
    std::vector<std::pair<double, std::vector<int>>> rest;
    for (const auto& [approach, lanes] : approaches) {
      if (placed.count(approach)) continue;
      const Vector2d d = town.lane(lanes.front()).centre.points().back() - junction.centre;
      std::vector<int> phase = lanes;
      std::sort(phase.begin(), phase.end());
      rest.emplace_back(std::atan2(d.y(), d.x()), std::move(phase));
    }
    std::sort(rest.begin(), rest.end());
    for (auto& [bearing, phase] : rest) light.phases.push_back(std::move(phase));
    light.offset_s = std::fmod(7.0 * junction_id, light.cycle_s());
    junction.traffic_light = static_cast<int>(town.traffic_lights.size());
    town.traffic_lights.push_back(std::move(light));
  }
}

}  // namespace jointsim::sim::opendrive
