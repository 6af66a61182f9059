#pragma once
// The lidar's return model: what a ray's echo looks like after the weather and the surface
// (README, "Sensor realism"). Received power, normalised so that a Lambertian
// target of reflectivity rho at normal incidence and range r in clear air gives rho / r^2:
//   P = rho cos(theta) / r^2 * exp(-2 alpha r)                    (two-way Beer-Lambert)
//   alpha = 3.912 / V (fog, Koschmieder) + 0.01 R^0.6 (rain, Goodin et al. 2019)
// A return is detected when P >= P_min = rho_ref / R_ref^2 (the data sheet's detection range).
// False returns (semantic `weather`), the sensor keeping the strongest echo of each ray:
//  - fog backscatter (Hahner et al., ICCV 2021): a soft target of differential reflectivity
//    beta = 0.046 / V per m per sr over the pulse's range cell, peaking where the receiver's
//    field of view takes in the beam; its speckle-distributed power (exponential, Goodman) is
//    detected with probability exp(-P_min / P_fog);
//  - rain drops (Marshall-Palmer sizes, Fresnel-reflecting spheres as in LISA, Kilic et al.
//    2021): the drops large enough to be detected inside the beam form a Poisson process along
//    the ray.
// Every draw comes from a counter-based generator keyed by (seed, tick, ray).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/random.h"
#include "sim/lidar/return_model_config.h"

namespace jointsim::sim {

// --- The closed forms (each tested against hand-worked numbers) ---

/// Koschmieder: the extinction at which a black object's contrast falls to 2 % over V,
/// alpha = -ln(0.02) / V = 3.912 / V. 0 for V <= 0 (no fog).
double FogExtinctionPerM(double visibility_m);
/// Goodin et al. 2019, Electronics 8(1):89: alpha = a R^0.6 per m, a = 0.01, R in mm/h.
double RainExtinctionPerM(double rain_mm_per_h, double coefficient = 0.01);
double WeatherExtinctionPerM(const WeatherConfig& weather);
/// exp(-2 alpha r): the power that survives the way out and back.
double TwoWayTransmission(double alpha_per_m, double range_m);
/// rho cos(theta) exp(-2 alpha r) / r^2, the normalised received power.
double ReceivedPower(double reflectivity, double cos_incidence, double range_m, double alpha_per_m);
/// P_min = rho_ref / R_ref^2.
double DetectionThreshold(const MaterialsConfig& materials);
/// The largest r with ReceivedPower(rho, cos, r, alpha) >= p_min:
/// r = W(alpha sqrt(rho cos / p_min)) / alpha with Lambert's W, sqrt(rho cos / p_min) for
/// alpha = 0.
double MaxDetectableRange(double reflectivity, double cos_incidence, double alpha_per_m,
                          double p_min);
/// Hahner et al.'s fog backscatter coefficient beta = 0.046 / MOR (1 / (m sr)), MOR = V.
double FogBackscatterPerMSr(double visibility_m);
/// Mean power of the fog's soft-target echo at its peak R_o (the full-overlap range):
/// pi beta (c tau / 2) exp(-2 alpha R_o) / R_o^2, in the units of ReceivedPower.
double FogEchoMeanPower(const WeatherConfig& weather);
/// Probability that a ray's fog echo is detected: exp(-P_min / P_fog).
double FogFalseReturnProbability(const WeatherConfig& weather, double p_min);
/// Marshall-Palmer slope Lambda = 4.1 R^-0.21 per mm (N0 = 8000 per m^3 per mm).
double MarshallPalmerSlopePerMm(double rain_mm_per_h);

/// One ray's echoes after the weather and the surface.
struct RayReturn {
  enum class Kind : uint8_t { kLost, kSurface, kWeather };
  Kind kind = Kind::kLost;
  float range_m = 0.0f;      ///< the surface's true range, or the false return's range
  float intensity = 0.0f;    ///< [0, 1]: the HDL-64E's 8-bit value / 255
  float noise_scale = 1.0f;  ///< multiplies the range noise (grows with the attenuation)
};

/// The model for one lidar config; built once, shared read-only by every column's thread.
class ReturnModel {
 public:
  ReturnModel(const WeatherConfig& weather, const MaterialsConfig& materials, double min_range_m,
              double max_range_m, double legacy_attenuation_per_m);

  /// The ray's return. `hit` false: the ray met nothing (weather may still echo). The surface
  /// reflectivity is used only with materials on; `rng` is the (seed, tick) weather generator.
  /// Inline: most rays of a clear revolution need only the surface's few operations.
  RayReturn Evaluate(bool hit, float range_m, float cos_incidence, float reflectivity,
                     const core::CounterRng& rng, uint64_t ray) const;

  bool weather_active() const { return alpha_per_m_ > 0.0; }
  bool false_returns_active() const { return fog_probability_ > 0.0 || !drop_count_.empty(); }
  double alpha_per_m() const { return alpha_per_m_; }
  double p_min() const { return p_min_; }
  double fog_probability() const { return fog_probability_; }
  /// Expected number of detectable drops in the beam between min_range and range_m.
  double ExpectedDrops(double range_m) const;

 private:
  static constexpr double kMaxNoiseScale = 10.0;  ///< the range noise's growth at most
  struct Echo {
    double power = 0.0;  ///< normalised received power, 0: none
    double range_m = 0.0;
  };
  /// The fog's echo in front of limit_m, or none; also none when its power is at most
  /// floor_power (it could not win).
  Echo FogEcho(double limit_m, double floor_power, const core::CounterRng& rng, uint64_t ray) const;
  Echo DropEcho(double limit_m, const core::CounterRng& rng, uint64_t ray) const;
  /// The false returns' part of Evaluate: the strongest weather echo replaces `out` when it
  /// beats the surface's power.
  void AddWeatherEcho(bool hit, float range_m, double surface_power, const core::CounterRng& rng,
                      uint64_t ray, RayReturn& out) const;
  float Intensity(double power, double range_m) const;

  WeatherConfig weather_;
  MaterialsConfig materials_;
  double min_range_m_, max_range_m_, legacy_attenuation_per_m_;
  double alpha_per_m_ = 0.0;
  double p_min_ = 0.0;
  double fog_mean_power_ = 0.0, fog_probability_ = 0.0;
  double drop_slope_per_mm_ = 0.0;
  double drop_step_m_ = 0.05;
  std::vector<double> drop_count_;     ///< cumulative expected drops at min_range + k * step
  double drop_probability_end_ = 0.0;  ///< 1 - exp(-drop_count_.back()): rays past the table
  std::array<float, 256> intensity_levels_{};  ///< v / 255 for the 8-bit value v
};

inline float ReturnModel::Intensity(double power, double range_m) const {
  // Range-compensated, as Velodyne's calibrated reflectivity: 0..100 for diffuse targets
  // (percent), 101..255 for retro-reflectors; 8 bits, reported / 255.
  // round(min(x, 255)) = min(255, round(x)); for 0 <= x <= 255 round half away from zero is
  // the integer part plus one when the fraction is at least a half (both exact in double).
  const double x = std::min(255.0, 100.0 * power * range_m * range_m);
  const auto whole = static_cast<int64_t>(x);
  // Without a branch: the fraction is a coin toss per ray, and a mispredicted branch costs more
  // than the rest of this function.
  const int64_t up = x - static_cast<double>(whole) >= 0.5 ? 1 : 0;
  return intensity_levels_[static_cast<size_t>(whole + up)];
}

inline RayReturn ReturnModel::Evaluate(bool hit, float range_m, float cos_incidence,
                                       float reflectivity, const core::CounterRng& rng,
                                       uint64_t ray) const {
  const double r = range_m;
  const double transmission =
      !hit ? 0.0 : (alpha_per_m_ > 0.0 ? TwoWayTransmission(alpha_per_m_, r) : 1.0);
  RayReturn out;
  double surface_power = 0.0;
  if (hit) {
    const double rho = materials_.enabled ? reflectivity : materials_.reference_reflectivity;
    surface_power = rho * cos_incidence * transmission / (r * r);
    const bool detected = (!materials_.enabled && !weather_active()) || surface_power >= p_min_;
    if (detected) {
      out.kind = RayReturn::Kind::kSurface;
      out.range_m = range_m;
      out.intensity =
          materials_.enabled
              ? Intensity(surface_power, r)
              : static_cast<float>(cos_incidence * std::exp(-legacy_attenuation_per_m_ * r) *
                                   transmission);
      out.noise_scale =
          weather_active()
              ? static_cast<float>(std::min(kMaxNoiseScale, 1.0 / std::sqrt(transmission)))
              : 1.0f;
    }
  }
  if (false_returns_active()) AddWeatherEcho(hit, range_m, surface_power, rng, ray, out);
  return out;
}

}  // namespace jointsim::sim
