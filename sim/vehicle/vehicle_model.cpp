#include "sim/vehicle/vehicle_model.h"

namespace jointsim::sim {

const std::vector<VehicleModel>& VehicleModels() {
  // sedan: Tesla Model 3 (4.69 x 1.85 x 1.44 m, wheelbase 2.875 m). The others are typical of
  // their class: a VW Golf-sized hatchback, a mid-size SUV, a panel van and a box truck.
  static const std::vector<VehicleModel> kModels = {
      {"sedan", 4.69, 1.85, 1.44, 2.875, 1850.0, 3.5, 8.0, 0.61, 1.2},
      {"hatchback", 4.26, 1.79, 1.46, 2.62, 1300.0, 3.0, 8.0, 0.63, 1.2},
      {"suv", 4.85, 1.95, 1.74, 2.85, 2100.0, 3.0, 7.5, 0.60, 1.2},
      {"van", 5.30, 2.00, 2.10, 3.25, 2500.0, 2.2, 7.0, 0.58, 1.0},
      {"truck", 7.40, 2.40, 3.20, 4.40, 7500.0, 1.5, 6.0, 0.55, 0.8},
  };
  return kModels;
}

const VehicleModel* FindVehicleModel(const std::string& name) {
  for (const auto& m : VehicleModels()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

}  // namespace jointsim::sim
