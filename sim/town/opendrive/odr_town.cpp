#include "sim/town/opendrive/odr_town.h"

#include <algorithm>

#include "sim/town/geometry.h"
#include "sim/town/opendrive/odr_build.h"
#include "sim/town/opendrive/odr_parse.h"

namespace jointsim::sim::opendrive {

std::filesystem::path ResolveMapPath(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p;
  return std::filesystem::path(JOINTSIM_REPOSITORY_ROOT) / p;
}

namespace {

// A build of map into town with its roads sampled, the step every use starts with.
OdrBuild SampledBuild(const Map& map, const TownConfig& config, Town* town) {
  OdrBuild build;
  build.map = &map;
  build.config = &config;
  build.town = town;
  build.warnings = &town->warnings;
  SampleRoads(&build);
  return build;
}

}  // namespace

Town BuildOpenDriveTown(const TownConfig& config) {
  const Map map = ParseOpenDrive(ResolveMapPath(config.opendrive));
  Town town;
  town.name = config.opendrive;
  town.warnings = map.warnings;
  OdrBuild build = SampledBuild(map, config, &town);
  BuildOdrLaneGraph(&build);
  if (town.lanes.empty()) {
    throw MapError(map.file + ": no driving lane of the map can carry traffic");
  }
  AddOdrTrafficLights(&build);

  town_detail::MeshSet meshes;
  town_detail::DecorRng rng(/*stream=*/1);
  AddOdrRoadGeometry(build, &meshes);
  AddOdrDecorations(build, &rng, &meshes, &town);
  town_detail::FinishMeshes(&meshes, &town);
  return town;
}

LinkGaps MeasureLinkGaps(const TownConfig& config) {
  const Map map = ParseOpenDrive(ResolveMapPath(config.opendrive));
  Town town;
  OdrBuild build = SampledBuild(map, config, &town);
  LinkPieces(&build);
  LinkGaps gaps;
  for (const Piece& p : build.pieces) {
    for (int s : p.successors) {
      ++gaps.links;
      gaps.largest_gap_m =
          std::max(gaps.largest_gap_m, (p.points.back() - build.pieces[s].points.front()).norm());
    }
  }
  return gaps;
}

}  // namespace jointsim::sim::opendrive
