// Towns from the shipped OpenDRIVE maps: facts counted from the XML here, independently of the
// builder, against the Town; continuity of every lane link; lights; decorations off the lanes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <pugixml.hpp>
#include <string>

#include "sim/town/opendrive/odr_town.h"
#include "sim/town/town.h"

namespace jointsim::sim {
namespace {

std::string MapPath(const std::string& name) {
  return std::string(JOINTSIM_SOURCE_DIR) + "/assets/maps/" + name;
}

Town BuildMap(const std::string& name) {
  TownConfig config;
  config.opendrive = "assets/maps/" + name;  // relative: from the repository root
  return BuildTown(config);
}

/// Counted straight from the XML: driving lanes, their reference-line length (non-junction
/// roads: the sum of geometry lengths times the driving lanes), junctions, traffic-light signals.
struct XmlFacts {
  int driving_lanes = 0;
  double driving_length_m = 0.0;
  int junctions = 0;
  int light_signals = 0;
};

XmlFacts CountXml(const std::string& name) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(MapPath(name).c_str()));
  XmlFacts facts;
  const pugi::xml_node root = doc.child("OpenDRIVE");
  for (const pugi::xml_node& road : root.children("road")) {
    double length = 0.0;
    for (const pugi::xml_node& g : road.child("planView").children("geometry"))
      length += g.attribute("length").as_double();
    int driving = 0;
    for (const pugi::xml_node& section : road.child("lanes").children("laneSection")) {
      for (const char* side : {"left", "right"}) {
        for (const pugi::xml_node& lane : section.child(side).children("lane"))
          driving += std::string(lane.attribute("type").value()) == "driving";
      }
    }
    facts.driving_lanes += driving;
    if (std::string(road.attribute("junction").value()) == "-1")
      facts.driving_length_m += length * driving;
    for (const pugi::xml_node& s : road.child("signals").children("signal")) {
      facts.light_signals += std::string(s.attribute("type").value()) == "1000001" &&
                             std::string(s.attribute("dynamic").value()) == "yes";
    }
  }
  for ([[maybe_unused]] const pugi::xml_node& j : root.children("junction")) ++facts.junctions;
  return facts;
}

int TurnaroundCount(const Town& town) {
  int count = 0;
  for (const Junction& j : town.junctions)
    count += j.incoming_lanes.size() == 1 && j.connectors.size() == 1;
  return count;
}

TEST(OpenDriveTownTest, Town01MatchesItsXml) {
  const XmlFacts xml = CountXml("Town01.xodr");
  const Town town = BuildMap("Town01.xodr");
  int road_lanes = 0;
  for (const Lane& lane : town.lanes) road_lanes += lane.kind == LaneKind::kRoad;
  // Town01 has one lane section per road, so each driving lane is one Town lane.
  EXPECT_EQ(xml.driving_lanes, 124);
  EXPECT_EQ(static_cast<int>(town.lanes.size()), xml.driving_lanes);
  EXPECT_EQ(road_lanes, 52);
  // Lane centres on arcs are offset from the reference line; the two directions' offsets
  // cancel to within 0.5 % (laneOffset shifts some roads).
  EXPECT_NEAR(town.RoadLaneLength(), xml.driving_length_m, 0.005 * xml.driving_length_m);
  std::printf(
      "Town01: %zu lanes (%d road), driving-lane length %.1f m (XML %.1f m), %zu junctions\n",
      town.lanes.size(), road_lanes, town.RoadLaneLength(), xml.driving_length_m,
      town.junctions.size());
  EXPECT_EQ(xml.junctions, 12);
  EXPECT_EQ(static_cast<int>(town.junctions.size()), xml.junctions);  // no turnarounds
  EXPECT_TRUE(town.warnings.empty()) << town.warnings.front();
  // Its 36 signals, one per approach of its 12 T junctions, each a phase of its light.
  EXPECT_EQ(xml.light_signals, 36);
  ASSERT_EQ(town.traffic_lights.size(), 12u);
  size_t phases = 0;
  for (const TrafficLight& light : town.traffic_lights) {
    phases += light.phases.size();
    for (const auto& phase : light.phases) EXPECT_FALSE(phase.empty());
  }
  EXPECT_EQ(static_cast<int>(phases), xml.light_signals);
  for (const Junction& j : town.junctions) EXPECT_GE(j.traffic_light, 0);
  // Roads posted 25 mph; connecting roads without a record take the roads' limit.
  for (const Lane& lane : town.lanes) {
    EXPECT_FALSE(lane.successors.empty());
    if (lane.kind == LaneKind::kRoad) {
      EXPECT_NEAR(lane.speed_limit_mps, 25 * 0.44704, 1e-9);
    }
  }
}

TEST(OpenDriveTownTest, Town01SiblingConnectorsThatStartSideBySideTakeTurns) {
  // Town01.xodr's connecting roads run straight for ~5 m before they turn: a driver going
  // straight would close on a slow one turning off beside it, so such siblings conflict.
  const Town town = BuildMap("Town01.xodr");
  int siblings = 0, conflicting = 0;
  for (const Junction& junction : town.junctions) {
    for (int a : junction.connectors) {
      for (int b : junction.connectors) {
        if (a >= b || town.lane(a).predecessors != town.lane(b).predecessors) continue;
        ++siblings;
        const auto& conflicts = town.lane(a).conflicts;
        const bool conflict = std::find(conflicts.begin(), conflicts.end(), b) != conflicts.end();
        conflicting += conflict;
        const double s =
            std::min({8.0, town.lane(a).centre.length(), town.lane(b).centre.length()});
        const double apart =
            (town.lane(a).centre.PointAt(s) - town.lane(b).centre.PointAt(s)).norm();
        EXPECT_EQ(conflict, apart < 3.0) << a << " " << b << " " << apart;
      }
    }
  }
  EXPECT_EQ(siblings, 36);  // 12 T junctions, three approaches with two movements each
  std::printf("Town01: %d of %d sibling connector pairs conflict\n", conflicting, siblings);
  EXPECT_GT(conflicting, 0);
}

TEST(OpenDriveTownTest, EveryLaneLinkOfTheShippedMapsMeetsWithinTwoCentimetres) {
  for (const std::string name :
       {"Town01.xodr", "fabriksgatan_traffic_lights.xodr", "curves.xodr"}) {
    TownConfig config;
    config.opendrive = MapPath(name);  // absolute works too
    const opendrive::LinkGaps gaps = opendrive::MeasureLinkGaps(config);
    std::printf("%s: %d links, largest gap %.3g m\n", name.c_str(), gaps.links, gaps.largest_gap_m);
    if (name != "curves.xodr") {  // curves: one road of one section, no links
      EXPECT_GT(gaps.links, 0);
    }
    EXPECT_LE(gaps.largest_gap_m, 0.02) << name;
    // And in the Town every successor starts where its lane ends.
    const Town town = BuildTown(config);
    for (const Lane& lane : town.lanes) {
      for (int s : lane.successors)
        EXPECT_LE((lane.centre.points().back() - town.lane(s).centre.points().front()).norm(),
                  0.02);
    }
  }
}

TEST(OpenDriveTownTest, FabriksgatanHasOneSignalisedJunctionAndTurnsRoundAtItsOpenEnds) {
  const XmlFacts xml = CountXml("fabriksgatan_traffic_lights.xodr");
  const Town town = BuildMap("fabriksgatan_traffic_lights.xodr");
  EXPECT_EQ(xml.light_signals, 1);
  ASSERT_EQ(town.traffic_lights.size(), 1u);
  // No controllers in the file: one phase per approach of the 4-way junction.
  EXPECT_EQ(town.traffic_lights[0].phases.size(), 4u);
  // Three long arms end open and get a turnaround each; road 1 is a 16.9 m stub, too short to
  // turn round in: its lane in and the three connectors into it are dropped, one warning each
  // (12 connectors in the file, 9 used), and its lane out still enters the junction.
  EXPECT_EQ(TurnaroundCount(town), 3);
  EXPECT_EQ(town.junction(town.traffic_lights[0].junction_id).connectors.size(), 9u);
  EXPECT_EQ(town.junction(town.traffic_lights[0].junction_id).incoming_lanes.size(), 4u);
  ASSERT_EQ(town.warnings.size(), 4u);
  EXPECT_NE(town.warnings[0].find("fabriksgatan_traffic_lights.xodr:122: road 1 lane -1 leads "
                                  "nowhere"),
            std::string::npos)
      << town.warnings[0];
}

TEST(OpenDriveTownTest, CurvesIsOneTwoWayRoadClosedByTurnarounds) {
  const XmlFacts xml = CountXml("curves.xodr");
  const Town town = BuildMap("curves.xodr");
  int road_lanes = 0;
  for (const Lane& lane : town.lanes) road_lanes += lane.kind == LaneKind::kRoad;
  EXPECT_EQ(road_lanes, 2);
  EXPECT_EQ(TurnaroundCount(town), 2);
  // Each lane is cut back 8 m at both ends for the turnarounds.
  EXPECT_NEAR(town.RoadLaneLength(), xml.driving_length_m - 4 * 8.0, 0.005 * xml.driving_length_m);
}

TEST(OpenDriveTownTest, DecorationsStandOffEveryLane) {
  for (const std::string name :
       {"Town01.xodr", "fabriksgatan_traffic_lights.xodr", "curves.xodr"}) {
    const Town town = BuildMap(name);
    EXPECT_GT(town.footprints.size(), 100u) << name;
    for (const Footprint& f : town.footprints) {
      const double reach = f.shape == Footprint::Shape::kCircle
                               ? f.radius_m
                               : std::hypot(f.half_length_m, f.half_width_m);
      for (const Lane& lane : town.lanes) {
        const double d = lane.centre.Project(f.centre).distance_m;
        // The footprint's bounding circle may not reach into the lane.
        ASSERT_GT(d, 0.5 * lane.width_m) << name << " lane " << lane.id;
        if (f.shape == Footprint::Shape::kCircle) {
          ASSERT_GT(d - reach, 0.5 * lane.width_m);
        }
      }
    }
  }
}

TEST(OpenDriveTownTest, BuildingTwiceGivesTheSameTown) {
  const Town a = BuildMap("fabriksgatan_traffic_lights.xodr");
  const Town b = BuildMap("fabriksgatan_traffic_lights.xodr");
  ASSERT_EQ(a.lanes.size(), b.lanes.size());
  for (size_t i = 0; i < a.lanes.size(); ++i) {
    EXPECT_EQ(a.lanes[i].centre.points(), b.lanes[i].centre.points());
    EXPECT_EQ(a.lanes[i].conflicts, b.lanes[i].conflicts);
  }
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t i = 0; i < a.meshes.size(); ++i)
    EXPECT_EQ(a.meshes[i].vertices, b.meshes[i].vertices);
}

/// A straight 120 m two-way road rising 5 % from 2 m, with a traffic-light signal but no
/// junction for it to control, written to a temporary file.
std::string WriteHillRoad() {
  const std::string path = ::testing::TempDir() + "/hill_road.xodr";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(R"(<?xml version="1.0"?>
<OpenDRIVE>
  <road id="1" length="120" junction="-1">
    <planView>
      <geometry s="0" x="0" y="0" hdg="0" length="120"><line/></geometry>
    </planView>
    <elevationProfile><elevation s="0" a="2" b="0.05" c="0" d="0"/></elevationProfile>
    <lanes>
      <laneSection s="0">
        <left><lane id="1" type="driving"><width sOffset="0" a="3.5" b="0" c="0" d="0"/></lane></left>
        <center><lane id="0" type="none"/></center>
        <right><lane id="-1" type="driving"><width sOffset="0" a="3.5" b="0" c="0" d="0"/></lane></right>
      </laneSection>
    </lanes>
    <signals>
      <signal id="5" s="60" t="-4" dynamic="yes" type="1000001" orientation="+"/>
    </signals>
  </road>
</OpenDRIVE>
)",
             f);
  std::fclose(f);
  return path;
}

TEST(OpenDriveTownTest, ElevationLiftsTheRoadMeshAndAnUnusedSignalIsAWarning) {
  TownConfig config;
  config.opendrive = WriteHillRoad();
  const Town town = BuildTown(config);
  // Vehicles stay planar: lanes are 2-D; the road surface follows z = 2 + 0.05 x (+1 cm).
  const TriangleMesh* road = nullptr;
  for (const TriangleMesh& mesh : town.meshes) {
    if (mesh.semantic == SemanticClass::kRoad) road = &mesh;
  }
  ASSERT_NE(road, nullptr);
  double worst = 0.0, highest = 0.0;
  for (const Eigen::Vector3f& v : road->vertices) {
    if (std::abs(v.y()) > 3.6 || v.x() < -1e-3 || v.x() > 120.001) continue;  // the road strip
    worst = std::max(worst, std::abs(v.z() - (2.0 + 0.05 * v.x() + 0.01)));
    highest = std::max(highest, static_cast<double>(v.z()));
  }
  EXPECT_LT(worst, 0.03);  // a strip quad takes its stations' mean height: within one step's rise
  EXPECT_NEAR(highest, 8.01, 0.03);
  // Two lanes joined by two turnarounds, and the signal controls nothing.
  EXPECT_EQ(town.lanes.size(), 4u);
  EXPECT_TRUE(town.traffic_lights.empty());
  ASSERT_EQ(town.warnings.size(), 1u);
  EXPECT_NE(town.warnings[0].find("hill_road.xodr:16: signal 5 on road 1 controls no lane"),
            std::string::npos)
      << town.warnings[0];
}

}  // namespace
}  // namespace jointsim::sim
