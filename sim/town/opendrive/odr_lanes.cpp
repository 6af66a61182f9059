// OpenDRIVE lanes into the Town's lane graph: one piece per driving lane and lane section,
// links between piece ends, turnarounds where a lane leads nowhere, chains of pieces merged
// into Town lanes, junctions with their connectors and conflicts.

#include <algorithm>
#include <cmath>
#include <set>

#include "core/pose2.h"
#include "sim/town/opendrive/odr_build.h"
#include "sim/town/road_network.h"

namespace jointsim::sim::opendrive {
namespace {

using Eigen::Vector2d;

/// A lane end at a section boundary: the piece, and whether it is the end at the section's
/// start (smaller s).
struct End {
  int piece = -1;
  bool at_section_start = true;
};

bool Exits(const Piece& p, bool at_section_start) {
  return p.travels_along_s() ? !at_section_start : at_section_start;
}

/// Where a piece's end at its section's start or end lies.
Vector2d EndPoint(const Piece& p, bool at_section_start) {
  return at_section_start == p.travels_along_s() ? p.points.front() : p.points.back();
}

/// Links two lane ends that touch: traffic leaves one and enters the other. Ends that both
/// leave or both enter (a link of two lanes of opposite directions) carry no traffic. An
/// implied link (no link written; the same lane id across a section boundary) is taken only
/// where the two ends meet (within 5 cm), so a lane opening beside it is not mistaken for it.
void Join(OdrBuild* b, const End& x, const End& y, bool implied = false) {
  if (x.piece < 0 || y.piece < 0) return;
  if (implied && (EndPoint(b->pieces[x.piece], x.at_section_start) -
                  EndPoint(b->pieces[y.piece], y.at_section_start))
                         .norm() > 0.05) {
    return;
  }
  const bool x_exits = Exits(b->pieces[x.piece], x.at_section_start);
  const bool y_exits = Exits(b->pieces[y.piece], y.at_section_start);
  if (x_exits == y_exits) return;
  const int from = x_exits ? x.piece : y.piece;
  const int to = x_exits ? y.piece : x.piece;
  auto& succ = b->pieces[from].successors;
  if (std::find(succ.begin(), succ.end(), to) == succ.end()) succ.push_back(to);
}

int PieceOf(const OdrBuild& b, int road, int section, int lane) {
  const auto it = b.piece_of.find({road, section, lane});
  return it == b.piece_of.end() ? -1 : it->second;
}

/// The lane `lane` of road `road` at its start (section 0) or its end (last section).
End RoadEnd(const OdrBuild& b, int road, bool at_start, int lane) {
  const int section = at_start ? 0 : static_cast<int>(b.map->roads[road].sections.size()) - 1;
  return {PieceOf(b, road, section, lane), at_start};
}

double SpeedOf(const Road& road, const LaneRecord& lane, double s0, double s1, bool* found) {
  double best = INFINITY;
  for (const Cubic& c : lane.speeds) best = std::min(best, c.a);
  if (lane.speeds.empty()) {
    // Road type records in force over [s0, s1].
    for (size_t i = 0; i < road.speed.size(); ++i) {
      const double from = road.speed[i].s0;
      const double to = i + 1 < road.speed.size() ? road.speed[i + 1].s0 : INFINITY;
      if (to > s0 + 1e-9 && from < s1 - 1e-9) best = std::min(best, road.speed[i].a);
    }
  }
  *found = std::isfinite(best);
  return best;
}

void MakePieces(OdrBuild* b) {
  const Map& map = *b->map;
  for (size_t r = 0; r < map.roads.size(); ++r) {
    const Road& road = map.roads[r];
    for (size_t k = 0; k < road.sections.size(); ++k) {
      const SectionSamples& samples = b->samples[r][k];
      for (size_t i = 0; i < samples.spans.front().size(); ++i) {
        const LaneSpan& first = samples.spans.front()[i];
        if (first.type != LaneType::kDriving) continue;
        Piece piece;
        piece.road = static_cast<int>(r);
        piece.section = static_cast<int>(k);
        piece.lane_id = first.id;
        piece.junction = road.in_junction() ? map.JunctionIndex(road.junction) : -1;
        double width_sum = 0.0, widest = 0.0;
        for (size_t j = 0; j < samples.s.size(); ++j) {
          const LaneSpan& span = samples.spans[j][i];
          piece.points.push_back(OffsetPoint(samples.ref[j], span.centre_t_m()));
          width_sum += span.width_m();
          widest = std::max(widest, span.width_m());
        }
        if (widest <= 1e-6) continue;  // the parser warned about it
        piece.width_m = width_sum / static_cast<double>(samples.s.size());
        if (!piece.travels_along_s()) std::reverse(piece.points.begin(), piece.points.end());
        const LaneRecord* record = road.sections[k].Find(first.id);
        piece.speed_mps =
            SpeedOf(road, *record, road.sections[k].s, road.SectionEnd(k), &piece.explicit_speed);
        if (!piece.explicit_speed) piece.speed_mps = b->config->default_speed_mps;
        b->piece_of[{piece.road, piece.section, piece.lane_id}] =
            static_cast<int>(b->pieces.size());
        b->pieces.push_back(std::move(piece));
      }
    }
  }
}

/// Lane links inside a road (between its sections) and across road links.
void LinkRoads(OdrBuild* b) {
  const Map& map = *b->map;
  for (size_t r = 0; r < map.roads.size(); ++r) {
    const Road& road = map.roads[r];
    const int ri = static_cast<int>(r);
    const int last = static_cast<int>(road.sections.size()) - 1;
    for (int k = 0; k <= last; ++k) {
      for (const LaneRecord& lane : road.sections[k].lanes) {
        const int piece = PieceOf(*b, ri, k, lane.id);
        if (piece < 0) continue;
        if (k < last) {  // to the next section; the same id when the link is not written
          const int next = lane.successor.value_or(lane.id);
          Join(b, {piece, false}, {PieceOf(*b, ri, k + 1, next), true}, !lane.successor);
        }
        if (k > 0) {
          const int previous = lane.predecessor.value_or(lane.id);
          Join(b, {piece, true}, {PieceOf(*b, ri, k - 1, previous), false}, !lane.predecessor);
        }
        const auto link_to_road = [&](const std::optional<RoadLink>& link,
                                      const std::optional<int>& other_lane, bool at_start) {
          if (!link || link->to_junction || !other_lane) return;
          const int other = map.RoadIndex(link->element_id);
          const End there = RoadEnd(*b, other, link->contact_start, *other_lane);
          if (there.piece < 0) {
            b->Warn(lane.line, "road " + road.id + " lane " + std::to_string(lane.id) +
                                   " links to lane " + std::to_string(*other_lane) + " of road " +
                                   link->element_id + ", which is not a driving lane");
            return;
          }
          Join(b, {piece, at_start}, there);
        };
        if (k == last) link_to_road(road.successor, lane.successor, false);
        if (k == 0) link_to_road(road.predecessor, lane.predecessor, true);
      }
    }
  }
}

/// Junction connections: a lane of the incoming road meets a lane of the connecting road.
void LinkJunctions(OdrBuild* b) {
  const Map& map = *b->map;
  for (const JunctionRecord& junction : map.junctions) {
    for (const Connection& c : junction.connections) {
      const int in = map.RoadIndex(c.incoming_road);
      const int via = map.RoadIndex(c.connecting_road);
      const Road& incoming = map.roads[in];
      // Which end of the incoming road touches this junction.
      const auto touches = [&](const std::optional<RoadLink>& link) {
        return link && link->to_junction && link->element_id == junction.id;
      };
      bool at_start = touches(incoming.predecessor);
      if (!touches(incoming.predecessor) && !touches(incoming.successor)) {
        if (incoming.in_junction()) {
          // A connection between two connecting roads: use the incoming road's link to `via`.
          const auto links_via = [&](const std::optional<RoadLink>& link) {
            return link && !link->to_junction && link->element_id == c.connecting_road;
          };
          if (!links_via(incoming.predecessor) && !links_via(incoming.successor)) continue;
          at_start = links_via(incoming.predecessor);
        } else {
          b->Warn(c.line, "junction " + junction.id + ": incoming road " + c.incoming_road +
                              " is not linked to the junction (connection ignored)");
          continue;
        }
      }
      for (const LaneLink& link : c.lane_links) {
        const End from = RoadEnd(*b, in, at_start, link.from);
        const End to = RoadEnd(*b, via, c.contact_start, link.to);
        Join(b, from, to);
      }
    }
  }
}

void FillPredecessors(OdrBuild* b) {
  for (Piece& p : b->pieces) p.predecessors.clear();
  for (size_t i = 0; i < b->pieces.size(); ++i) {
    if (!b->pieces[i].alive) continue;
    for (int s : b->pieces[i].successors) b->pieces[s].predecessors.push_back(static_cast<int>(i));
  }
}

/// Lanes that lead nowhere (no successor and no turnaround) cannot carry traffic: drop them,
/// and the lanes that only lead to them, one warning each.
void PruneDeadEnds(OdrBuild* b) {
  for (bool changed = true; changed;) {
    changed = false;
    for (Piece& p : b->pieces) {
      if (!p.alive) continue;
      p.successors.erase(std::remove_if(p.successors.begin(), p.successors.end(),
                                        [&](int s) { return !b->pieces[s].alive; }),
                         p.successors.end());
      if (!p.successors.empty()) continue;
      p.alive = false;
      changed = true;
      const Road& road = b->map->roads[p.road];
      b->Warn(road.sections[p.section].line, "road " + road.id + " lane " +
                                                 std::to_string(p.lane_id) +
                                                 " leads nowhere (a dead end without a lane "
                                                 "back, or shorter than 25 m to turn round "
                                                 "in): not used by traffic");
    }
  }
  FillPredecessors(b);
}

bool IsConnector(const Piece& p) { return p.junction >= 0 || p.turnaround_junction >= 0; }

/// p's only successor q, if q's only predecessor is p and both belong to the same road (or the
/// same junction): they become one Town lane.
int MergedSuccessor(const OdrBuild& b, int p) {
  const Piece& a = b.pieces[p];
  if (a.successors.size() != 1) return -1;
  const int q = a.successors.front();
  const Piece& c = b.pieces[q];
  if (q == p || c.predecessors.size() != 1 || a.turnaround_junction >= 0 ||
      c.turnaround_junction >= 0) {
    return -1;
  }
  const bool same = IsConnector(a) ? (IsConnector(c) && a.junction == c.junction)
                                   : (!IsConnector(c) && a.road == c.road);
  return same ? q : -1;
}

TurnKind ClassifyTurn(const core::Polyline& centre) {
  const double turn =
      core::WrapAngle(centre.HeadingAt(centre.length(), 0.0) - centre.HeadingAt(0.0, 0.0));
  if (std::abs(turn) < 30.0 * core::kPi / 180.0) return TurnKind::kStraight;
  return turn > 0.0 ? TurnKind::kLeft : TurnKind::kRight;
}

/// Chains of merged pieces become Town lanes, in piece order (deterministic).
void MakeTownLanes(OdrBuild* b) {
  Town& town = *b->town;
  std::vector<int> merged_from(b->pieces.size(), -1);
  for (size_t p = 0; p < b->pieces.size(); ++p) {
    if (!b->pieces[p].alive) continue;
    const int q = MergedSuccessor(*b, static_cast<int>(p));
    if (q >= 0) merged_from[q] = static_cast<int>(p);
  }
  const auto emit_chain = [&](int head) {
    Lane lane;
    lane.id = static_cast<int>(town.lanes.size());
    std::vector<Vector2d> points;
    double width = 0.0, speed = INFINITY;
    bool explicit_speed = false;
    int count = 0;
    for (int p = head; p >= 0 && b->pieces[p].town_lane < 0; p = MergedSuccessor(*b, p)) {
      Piece& piece = b->pieces[p];
      piece.town_lane = lane.id;
      piece.chain_index = count;
      points.insert(points.end(), piece.points.begin(), piece.points.end());
      width += piece.width_m;
      speed = std::min(speed, piece.speed_mps);
      explicit_speed = explicit_speed || piece.explicit_speed;
      ++count;
    }
    const Piece& first = b->pieces[head];
    lane.kind = IsConnector(first) ? LaneKind::kConnector : LaneKind::kRoad;
    lane.centre = core::Polyline(std::move(points));
    lane.width_m = width / count;
    lane.speed_limit_mps = speed;
    lane.road_id = lane.kind == LaneKind::kRoad ? first.road : -1;
    if (lane.kind == LaneKind::kConnector) {
      lane.turn = first.turnaround_junction >= 0 ? TurnKind::kLeft : ClassifyTurn(lane.centre);
    }
    town.lanes.push_back(std::move(lane));
  };
  for (size_t p = 0; p < b->pieces.size(); ++p) {  // heads of open chains first
    if (b->pieces[p].alive && merged_from[p] < 0 && b->pieces[p].town_lane < 0)
      emit_chain(static_cast<int>(p));
  }
  for (size_t p = 0; p < b->pieces.size(); ++p) {  // what is left are closed loops
    if (b->pieces[p].alive && b->pieces[p].town_lane < 0) emit_chain(static_cast<int>(p));
  }
}

/// Town lane successors from piece successors (of each chain's last piece).
void LinkTownLanes(OdrBuild* b) {
  Town& town = *b->town;
  for (size_t p = 0; p < b->pieces.size(); ++p) {
    const Piece& piece = b->pieces[p];
    if (!piece.alive) continue;
    const int merged = MergedSuccessor(*b, static_cast<int>(p));
    if (merged >= 0 && b->pieces[merged].chain_index > 0) continue;  // inside its chain
    Lane& lane = town.lane(piece.town_lane);
    for (int s : piece.successors) {
      const int to = b->pieces[s].town_lane;
      if (std::find(lane.successors.begin(), lane.successors.end(), to) == lane.successors.end())
        lane.successors.push_back(to);
    }
  }
  for (Lane& lane : town.lanes) std::sort(lane.successors.begin(), lane.successors.end());
  for (const Lane& lane : town.lanes) {
    for (int s : lane.successors) town.lane(s).predecessors.push_back(lane.id);
  }
}

/// Connectors without a speed record take the slower of the lanes around them; turning
/// connectors at most kTurnSpeedLimitMps, as in the presets.
void ConnectorSpeeds(OdrBuild* b) {
  Town& town = *b->town;
  std::vector<bool> explicit_speed(town.lanes.size(), false);
  for (const Piece& p : b->pieces) {
    if (p.alive && p.explicit_speed) explicit_speed[p.town_lane] = true;
  }
  for (Lane& lane : town.lanes) {
    if (lane.kind != LaneKind::kConnector) continue;
    if (!explicit_speed[lane.id]) {
      double around = INFINITY;
      for (int n : lane.predecessors) around = std::min(around, town.lane(n).speed_limit_mps);
      for (int n : lane.successors) around = std::min(around, town.lane(n).speed_limit_mps);
      if (std::isfinite(around)) lane.speed_limit_mps = around;
    }
    if (lane.turn != TurnKind::kStraight)
      lane.speed_limit_mps = std::min(lane.speed_limit_mps, town_detail::kTurnSpeedLimitMps);
  }
}

/// Town junctions: one per map junction that kept a connector, then one per turnaround.
void MakeJunctions(OdrBuild* b) {
  Town& town = *b->town;
  b->town_junction_of.assign(b->map->junctions.size(), -1);
  std::vector<int> junction_of_lane(town.lanes.size(), -1);
  for (const Piece& p : b->pieces) {
    if (!p.alive || p.junction < 0 || b->town_junction_of[p.junction] >= 0) continue;
    Junction junction;
    junction.id = static_cast<int>(town.junctions.size());
    b->town_junction_of[p.junction] = junction.id;
    town.junctions.push_back(junction);
  }
  for (Piece& p : b->pieces) {
    if (!p.alive) continue;
    if (p.junction >= 0) junction_of_lane[p.town_lane] = b->town_junction_of[p.junction];
    if (p.turnaround_junction >= 0) {
      p.turnaround_junction = static_cast<int>(town.junctions.size());
      Junction junction;
      junction.id = p.turnaround_junction;
      town.junctions.push_back(junction);
      junction_of_lane[p.town_lane] = p.turnaround_junction;
    }
  }
  for (Lane& lane : town.lanes) {
    if (lane.kind != LaneKind::kConnector) continue;
    lane.junction_id = junction_of_lane[lane.id];
    town.junction(lane.junction_id).connectors.push_back(lane.id);
  }
  for (Lane& lane : town.lanes) {
    if (lane.kind != LaneKind::kRoad) continue;
    for (int s : lane.successors) {
      if (town.lane(s).kind != LaneKind::kConnector) continue;
      lane.junction_id = town.lane(s).junction_id;
      break;
    }
    if (lane.junction_id >= 0) town.junction(lane.junction_id).incoming_lanes.push_back(lane.id);
  }
  for (Junction& junction : town.junctions) {
    Vector2d sum = Vector2d::Zero();
    int count = 0;
    for (int c : junction.connectors) {
      for (const Vector2d& p : town.lane(c).centre.points()) {
        sum += p;
        ++count;
      }
    }
    junction.centre = sum / std::max(1, count);
    junction.radius_m = 0.0;
    for (int c : junction.connectors) {
      for (const Vector2d& p : town.lane(c).centre.points())
        junction.radius_m = std::max(junction.radius_m, (p - junction.centre).norm());
    }
  }
}

/// Connectors from the same lane that run side by side for their first metres conflict too:
/// traffic's leader search follows a driver's own path only, so one going straight would close
/// on a slow one turning off through the sibling before they part (Town01.xodr's connecting
/// roads run straight for ~5 m before they turn). They then take turns like crossing ones.
void AddSiblingConflicts(Town* town) {
  constexpr double kAlongM = 8.0;  ///< a car length and a half into the junction
  constexpr double kApartM = 3.0;  ///< centre lines this far apart: two trucks side by side
  for (const Junction& junction : town->junctions) {
    for (size_t i = 0; i < junction.connectors.size(); ++i) {
      for (size_t j = i + 1; j < junction.connectors.size(); ++j) {
        Lane& a = town->lane(junction.connectors[i]);
        Lane& b = town->lane(junction.connectors[j]);
        if (a.predecessors != b.predecessors) continue;
        const double s = std::min({kAlongM, a.centre.length(), b.centre.length()});
        if ((a.centre.PointAt(s) - b.centre.PointAt(s)).norm() >= kApartM) continue;
        a.conflicts.push_back(b.id);
        b.conflicts.push_back(a.id);
      }
    }
  }
  for (Lane& lane : town->lanes) {
    std::sort(lane.conflicts.begin(), lane.conflicts.end());
    lane.conflicts.erase(std::unique(lane.conflicts.begin(), lane.conflicts.end()),
                         lane.conflicts.end());
  }
}

}  // namespace

void SampleRoads(OdrBuild* build) {
  const SamplingConfig sampling{build->config->sampling_m, 0.02};
  for (const Road& road : build->map->roads) {
    std::vector<SectionSamples> sections;
    for (size_t k = 0; k < road.sections.size(); ++k)
      sections.push_back(SampleSection(road, k, sampling));
    build->samples.push_back(std::move(sections));
  }
}

void LinkPieces(OdrBuild* build) {
  MakePieces(build);
  LinkRoads(build);
  LinkJunctions(build);
  FillPredecessors(build);
}

void BuildOdrLaneGraph(OdrBuild* build) {
  LinkPieces(build);
  AddTurnarounds(build);
  PruneDeadEnds(build);
  MakeTownLanes(build);
  LinkTownLanes(build);
  ConnectorSpeeds(build);
  MakeJunctions(build);
  town_detail::ComputeConflicts(build->town);
  AddSiblingConflicts(build->town);
  // A turnaround takes one driver at a time: its way out of the bulb passes its way in.
  for (const Piece& p : build->pieces) {
    if (!p.alive || p.turnaround_junction < 0) continue;
    Lane& lane = build->town->lane(p.town_lane);
    lane.conflicts.push_back(lane.id);
    std::sort(lane.conflicts.begin(), lane.conflicts.end());
  }
}

}  // namespace jointsim::sim::opendrive
