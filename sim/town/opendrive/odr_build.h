#pragma once
// Private to sim/town: the state shared by the steps that turn an opendrive::Map into a Town
// (lane graph, signals, meshes, decorations), and those steps.

#include <Eigen/Core>
#include <map>
#include <tuple>
#include <vector>

#include "sim/town/geometry.h"
#include "sim/town/opendrive/lane_geometry.h"
#include "sim/town/opendrive/odr_map.h"
#include "sim/town/town.h"

namespace jointsim::sim::opendrive {

/// One driving lane of one lane section, sampled in its direction of travel (right-hand
/// traffic: negative ids along +s, positive ids against it).
struct Piece {
  int road = -1;     ///< index into Map::roads
  int section = -1;  ///< index into Road::sections
  int lane_id = 0;
  int junction = -1;  ///< Map::junctions index for connecting roads, else -1
  std::vector<Eigen::Vector2d> points;
  double width_m = 0.0;
  double speed_mps = 0.0;
  bool explicit_speed = false;                ///< from a speed record (else the default)
  std::vector<int> successors, predecessors;  ///< piece indices
  bool alive = true;
  int town_lane = -1;
  int chain_index = -1;          ///< position of the piece within its Town lane
  int turnaround_junction = -1;  ///< turnaround pieces: their Town junction
  bool travels_along_s() const { return lane_id < 0; }
};

/// Turnarounds start this far before a dead end and end this far into the lane back.
constexpr double kTurnaroundRunOutM = 8.0;
/// Dead-end lanes (and lanes back) shorter than this get no turnaround.
constexpr double kMinTurnaroundLaneM = 25.0;

struct OdrBuild {
  const Map* map = nullptr;
  const TownConfig* config = nullptr;
  std::vector<std::vector<SectionSamples>> samples;  ///< [road][section]
  std::vector<Piece> pieces;
  std::map<std::tuple<int, int, int>, int> piece_of;  ///< (road, section, lane id) -> piece
  std::vector<int> town_junction_of;                  ///< Map::junctions index -> Town id or -1
  Town* town = nullptr;
  std::vector<std::string>* warnings = nullptr;

  void Warn(int line, const std::string& what) const {
    warnings->push_back(map->file + ":" + std::to_string(line) + ": " + what);
  }
};

/// Samples every road's sections (OdrBuild::samples).
void SampleRoads(OdrBuild* build);

/// Pieces and their links from the map (lane links, road links, junction connections).
void LinkPieces(OdrBuild* build);

/// A turnaround for every dead-end piece with a lane back (odr_turnarounds.cpp).
void AddTurnarounds(OdrBuild* build);

/// LinkPieces, then turnarounds at dead ends, then Town lanes (chains of pieces merged), junctions
/// and connector conflicts.
void BuildOdrLaneGraph(OdrBuild* build);

/// Traffic lights from dynamic signals of type 1000001, grouped by controllers into phases.
void AddOdrTrafficLights(OdrBuild* build);

/// Road surfaces, sidewalks with curbs, junction and turnaround areas (elevation applied).
void AddOdrRoadGeometry(const OdrBuild& build, town_detail::MeshSet* meshes);

/// Poles, fences, houses and trees outside the outermost lanes, never on a lane or sidewalk.
void AddOdrDecorations(const OdrBuild& build, town_detail::DecorRng* rng,
                       town_detail::MeshSet* meshes, Town* town);

}  // namespace jointsim::sim::opendrive
