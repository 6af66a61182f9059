#pragma once
// The vehicle table: every model's size and limits. Dimensions are the outer box of the body
// (bumper to bumper, mirror-less width, ground to roof).

#include <string>
#include <vector>

namespace jointsim::sim {

struct VehicleModel {
  std::string name;
  double length_m = 4.5;
  double width_m = 1.8;
  double height_m = 1.5;
  double wheelbase_m = 2.7;
  double mass_kg = 1500.0;
  double max_accel_mps2 = 3.0;  ///< full throttle on a level road
  double max_decel_mps2 = 8.0;  ///< full brake
  double max_steer_rad = 0.61;  ///< road-wheel angle at full lock
  double max_steer_rate_radps = 1.2;
  double max_speed_mps = 55.0;  ///< top speed on a level road (scenario speeds are checked by it)
};

/// All models, in a fixed order.
const std::vector<VehicleModel>& VehicleModels();
/// The model with that name, or nullptr.
const VehicleModel* FindVehicleModel(const std::string& name);

}  // namespace jointsim::sim
