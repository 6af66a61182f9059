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
// Every draw comes from a counter-based generator keyed by (seed, tick, ray). With weather on,
// a packet's rays are evaluated together in single precision (EvaluateWeather), so that the
// model's loops vectorise: its draws are 32-bit counter hashes, its log and exp float_math.h's.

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

/// The rays of one packet for the weather model, as arrays so that its loops vectorise. The
/// caller fills every lane's inputs (an unused lane with active = 0).
struct WeatherRays {
  static constexpr int kLanes = 16;
  // Inputs.
  int32_t active[kLanes];  ///< 0: no ray, or one that can return nothing; its kind is kLost
  int32_t hit[kLanes];     ///< 1: the ray met a surface at range_m
  uint32_t ray[kLanes];    ///< the ray's number in the revolution: the draws' counter
  float range_m[kLanes];   ///< the surface's range (hits only)
  float cos_incidence[kLanes];
  float reflectivity[kLanes];  ///< the surface's (used with materials on)
  // Outputs.
  int32_t kind[kLanes];  ///< RayReturn::Kind
  float out_range_m[kLanes];
  float intensity[kLanes];
  float noise_scale[kLanes];
};

/// The weather draws' key for one revolution, from its (seed, tick) generator.
struct WeatherKey {
  uint32_t k0 = 0, k1 = 0;
};
WeatherKey WeatherKeyOf(const core::CounterRng& rng);
/// The most rays a revolution may have with weather on: the draws' 32-bit counter is ray x 8 +
/// slot.
constexpr int64_t kMaxWeatherRays = int64_t{1} << 29;

/// The model for one lidar config; built once, shared read-only by every column's thread.
class ReturnModel {
 public:
  ReturnModel(const WeatherConfig& weather, const MaterialsConfig& materials, double min_range_m,
              double max_range_m, double legacy_attenuation_per_m);

  /// A hit's return in clear air with materials on (the caller's case: weather_active() false,
  /// materials enabled), in double precision: the surface's echo, or none below the detection
  /// threshold. Inline: a clear revolution's rays need only these few operations.
  RayReturn Evaluate(float range_m, float cos_incidence, float reflectivity) const;

  /// Every lane's return with weather on: the surface's echo after the extinction, the fog's
  /// backscatter and the first detectable rain drop, the strongest shown (README, "Sensor
  /// realism"). Runs the AVX2 build of the code where the CPU has it, else the SSE2 one; both
  /// give the same bits (IEEE operations, no fused multiply-adds, integer hashes).
  void EvaluateWeather(const WeatherKey& key, WeatherRays& rays) const;
  /// The SSE2 build, and the AVX2 one (false, doing nothing, without AVX2): for the test that
  /// they agree.
  void EvaluateWeatherPortable(const WeatherKey& key, WeatherRays& rays) const;
  bool EvaluateWeatherAvx2(const WeatherKey& key, WeatherRays& rays) const;

  bool weather_active() const { return alpha_per_m_ > 0.0; }
  bool false_returns_active() const { return fog_probability_ > 0.0 || !drop_count_.empty(); }
  double alpha_per_m() const { return alpha_per_m_; }
  double p_min() const { return p_min_; }
  double fog_probability() const { return fog_probability_; }
  /// Expected number of detectable drops in the beam between min_range and range_m.
  double ExpectedDrops(double range_m) const;
  /// The range of the first drop for `expected` drops in front of it, expected in
  /// [0, WeatherLanes::drop_count_max): the inverse of ExpectedDrops, from a table in equal
  /// steps of the count (linear between them).
  float DropRange(float expected) const;
  /// DropRange in steps: the table position of `expected`, its entry (the one below, at most
  /// the second last), and an entry's range.
  float DropIndex(float expected) const {
    return expected / lanes_.drop_count_max * static_cast<float>(kDropInverseSteps);
  }
  static int DropEntry(float index) {
    return std::min(static_cast<int>(index), kDropInverseSteps - 1);
  }
  float DropTableEntry(int entry) const { return drop_range_by_count_[static_cast<size_t>(entry)]; }

  /// The parameters of EvaluateWeather's loops, in single precision.
  struct WeatherLanes {
    float minus_two_alpha_per_m, p_min, reference_reflectivity, max_range_m;
    bool materials;                        ///< false: surfaces keep CARLA's intensity
    float minus_legacy_attenuation_per_m;  ///< CARLA's, for materials off
    float fog_probability, fog_mean_power, fog_overlap_range_m;
    float drop_count_max;  ///< expected detectable drops along a whole ray; 0: no rain echoes
    float drop_slope_per_mm, beam_exit_m, beam_divergence_rad, drop_d_min_per_m2;
  };
  const WeatherLanes& weather_lanes() const { return lanes_; }

 private:
  float Intensity(double power, double range_m) const;

  double min_range_m_;
  double alpha_per_m_ = 0.0;
  double p_min_ = 0.0;
  double fog_mean_power_ = 0.0, fog_probability_ = 0.0;
  double drop_slope_per_mm_ = 0.0;
  double drop_step_m_ = 0.05;
  std::vector<double> drop_count_;          ///< cumulative expected drops at min_range + k * step
  std::vector<float> drop_range_by_count_;  ///< DropRange's table: kDropInverseSteps + 1 ranges
  static constexpr int kDropInverseSteps = 4096;
  WeatherLanes lanes_{};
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

inline RayReturn ReturnModel::Evaluate(float range_m, float cos_incidence,
                                       float reflectivity) const {
  RayReturn out;
  const double r = range_m;
  const double surface_power = static_cast<double>(reflectivity) * cos_incidence / (r * r);
  if (surface_power < p_min_) return out;
  out.kind = RayReturn::Kind::kSurface;
  out.range_m = range_m;
  out.intensity = Intensity(surface_power, r);
  return out;
}

}  // namespace jointsim::sim
