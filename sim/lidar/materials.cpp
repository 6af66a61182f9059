#include "sim/lidar/materials.h"

#include <array>

#include "core/random.h"

namespace jointsim::sim {
namespace {

struct PaintEntry {
  PaintColour colour;
  const char* name;
  double ReflectivityTable::*reflectivity;  ///< its entry in the table
  double share;  ///< Axalta Global Automotive Colour Popularity Report 2021 (rounded)
};
constexpr std::array<PaintEntry, kPaintColourCount> kPaints = {{
    {PaintColour::kWhite, "white", &ReflectivityTable::paint_white, 0.35},
    {PaintColour::kBlack, "black", &ReflectivityTable::paint_black, 0.19},
    {PaintColour::kGrey, "grey", &ReflectivityTable::paint_grey, 0.18},
    {PaintColour::kSilver, "silver", &ReflectivityTable::paint_silver, 0.10},
    {PaintColour::kBlue, "blue", &ReflectivityTable::paint_blue, 0.07},
    {PaintColour::kRed, "red", &ReflectivityTable::paint_red, 0.07},
    {PaintColour::kOther, "other", &ReflectivityTable::paint_other, 0.04},
}};

}  // namespace

const char* PaintColourName(PaintColour colour) {
  return kPaints[static_cast<size_t>(colour)].name;
}

double StaticReflectivity(const ReflectivityTable& table, SemanticClass semantic) {
  switch (semantic) {
    case SemanticClass::kRoad:
      return table.road;
    case SemanticClass::kSidewalk:
      return table.sidewalk;
    case SemanticClass::kGround:
      return table.ground;
    case SemanticClass::kBuilding:
      return table.building;
    case SemanticClass::kFence:
      return table.fence;
    case SemanticClass::kPole:
      return table.pole;
    case SemanticClass::kVegetation:
      return table.vegetation;
    default:
      return table.other;
  }
}

double PaintReflectivity(const ReflectivityTable& table, PaintColour colour) {
  return table.*kPaints[static_cast<size_t>(colour)].reflectivity;
}

double VehiclePartReflectivity(const ReflectivityTable& table, VehiclePart part,
                               PaintColour paint) {
  switch (part) {
    case VehiclePart::kGlass:
      return table.glass;
    case VehiclePart::kTailLight:
      return table.tail_light;
    case VehiclePart::kPlate:
      return table.plate;
    case VehiclePart::kTyre:
      return table.tyre;
    default:
      return PaintReflectivity(table, paint);
  }
}

double PaintShare(PaintColour colour) { return kPaints[static_cast<size_t>(colour)].share; }

PaintColour PaintFromUniform(double u) {
  double cumulative = 0.0;
  for (const PaintEntry& p : kPaints) {
    cumulative += p.share;
    if (u < cumulative) return p.colour;
  }
  return PaintColour::kOther;
}

PaintColour PaintForActor(uint64_t seed, int actor_id) {
  const core::CounterRng rng(seed, core::RandomPurpose::kVehiclePaint);
  return PaintFromUniform(rng.Uniform(static_cast<uint64_t>(actor_id)));
}

}  // namespace jointsim::sim
