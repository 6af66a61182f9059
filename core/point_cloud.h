#pragma once
// The point cloud perception receives: positions in the ego frame and intensity, nothing else
// (the simulator's labels never reach perception).

#include <vector>

namespace jointsim::core {

struct CloudPoint {
  float x_m = 0.0f;        ///< ego frame: forward
  float y_m = 0.0f;        ///< ego frame: left
  float z_m = 0.0f;        ///< ego frame: up from the ground under the ego
  float intensity = 0.0f;  ///< [0, 1]
};

using PointCloud = std::vector<CloudPoint>;

}  // namespace jointsim::core
