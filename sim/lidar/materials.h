#pragma once
// Surface reflectivity at the lidar's wavelength (905 nm) per surface class: one table
// (ReflectivityTable, `lidar.materials.reflectivity`), with its defaults' sources in
// return_model_config.h and in the README ("Sensor realism"). The return model
// (return_model.h) turns a reflectivity into received power and the reported intensity.

#include <cstdint>
#include <string_view>

#include "sim/lidar/return_model_config.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_mesh.h"

namespace jointsim::sim {

/// Body colours, with their share of the world's new cars (see PaintShare).
enum class PaintColour : uint8_t {
  kWhite = 0,
  kBlack,
  kGrey,
  kSilver,
  kBlue,
  kRed,
  kOther,  ///< brown, beige, green, yellow, ...
};
inline constexpr int kPaintColourCount = 7;
const char* PaintColourName(PaintColour colour);

/// Diffuse reflectivity (Lambertian-equivalent, 0..1; retro-reflectors above 1) at 905 nm, from
/// the table's entry for the class.
double StaticReflectivity(const ReflectivityTable& table, SemanticClass semantic);
double PaintReflectivity(const ReflectivityTable& table, PaintColour colour);
/// kPaint takes the paint's reflectivity; the other parts their own.
double VehiclePartReflectivity(const ReflectivityTable& table, VehiclePart part, PaintColour paint);

/// Share of new cars of each colour (sums to 1); PaintFromUniform maps u in [0, 1) onto the
/// colours by these shares, so a vehicle's colour is a pure function of one seeded draw.
double PaintShare(PaintColour colour);
PaintColour PaintFromUniform(double u);
/// A vehicle's colour, seeded per vehicle: the draw is keyed by (seed, actor id) alone.
PaintColour PaintForActor(uint64_t seed, int actor_id);

}  // namespace jointsim::sim
