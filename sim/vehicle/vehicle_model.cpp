#include "sim/vehicle/vehicle_model.h"

#include "sim/vehicle/vehicle_mesh.h"

namespace jointsim::sim {
namespace {

// Length, width (without mirrors), height and wheelbase are measured from each model's mesh
// (assets/vehicles/<name>.obj, made by scripts/make_vehicle_meshes.py to these sizes):
//   sedan      Tesla Model 3           4.69 x 1.85 x 1.44 m, wheelbase 2.875 m
//   hatchback  VW Golf-sized           4.26 x 1.79 x 1.46 m, wheelbase 2.62 m
//   suv        mid-size SUV            4.85 x 1.95 x 1.74 m, wheelbase 2.85 m
//   van        panel van               5.30 x 2.00 x 2.10 m, wheelbase 3.25 m
//   truck      cab-over box truck      7.40 x 2.40 x 3.20 m, wheelbase 4.40 m
std::vector<VehicleModel> BuildModels() {
  std::vector<VehicleModel> models = {
      // name, (dimensions from the mesh), mass, max accel, max decel, max steer, steer rate,
      // top speed (a Model 3 Long Range: 233 km/h; a Golf 1.5 TSI: 224 km/h; a mid-size SUV
      // and a panel van limited to about 200 and 160 km/h; a box truck governed to 110 km/h)
      {"sedan", 0, 0, 0, 0, 1850.0, 3.5, 8.0, 0.61, 1.2, 64.0},
      {"hatchback", 0, 0, 0, 0, 1300.0, 3.0, 8.0, 0.63, 1.2, 62.0},
      {"suv", 0, 0, 0, 0, 2100.0, 3.0, 7.5, 0.60, 1.2, 55.0},
      {"van", 0, 0, 0, 0, 2500.0, 2.2, 7.0, 0.58, 1.0, 44.0},
      {"truck", 0, 0, 0, 0, 7500.0, 1.5, 6.0, 0.55, 0.8, 30.0},
  };
  for (VehicleModel& m : models) {
    const VehicleMesh mesh = LoadVehicleMesh(VehicleMeshPath(m.name));
    m.length_m = mesh.length_m;
    m.width_m = mesh.width_m;
    m.height_m = mesh.height_m;
    m.wheelbase_m = mesh.wheelbase_m;
  }
  return models;
}

}  // namespace

const std::vector<VehicleModel>& VehicleModels() {
  // Loaded on first use; a missing or broken mesh throws std::runtime_error naming the file.
  static const std::vector<VehicleModel> kModels = BuildModels();
  return kModels;
}

const VehicleModel* FindVehicleModel(const std::string& name) {
  for (const auto& m : VehicleModels()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

}  // namespace jointsim::sim
