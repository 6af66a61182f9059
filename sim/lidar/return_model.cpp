#include "sim/lidar/return_model.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sim/lidar/float_math.h"

namespace jointsim::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSpeedOfLightMps = 299792458.0;
constexpr double kKoschmieder = 3.912;  // -ln(0.02): the 2 % contrast threshold
// Hahner et al. 2021 (LiDAR_fog_sim, ParameterSet): beta = 0.046 / MOR.
constexpr double kHahnerBetaTimesMor = 0.046;
// Marshall & Palmer 1948: N(D) = N0 exp(-Lambda D), N0 = 8000 per m^3 per mm.
constexpr double kMarshallPalmerN0 = 8000.0;
// A water drop returns the Fresnel reflectance at normal incidence, ((n - 1) / (n + 1))^2 with
// n = 1.33 at 905 nm, of the power it intercepts (a sphere's glint; LISA, Kilic et al. 2021).
constexpr double kDropReflectivity = 0.02;
// Fog echo range: Hahner et al.'s noise variant v4 adds 10 Beta(2, 20) m to the peak range
// (mean 0.91 m); for b >> a that is Gamma(2) scaled by 10 / 22, which one log draws.
constexpr double kFogRangeScaleM = 10.0 / 22.0;
constexpr double kDropTableEndM = 50.0;
constexpr float kMaxNoiseScale = 10.0f;  ///< the range noise's growth with the attenuation, at most

// Counters of one ray in the weather stream: ray x 8 + slot.
constexpr uint32_t kFogDetect = 0, kFogPower = 1, kFogRangeA = 2, kFogRangeB = 3, kDrop = 4,
                   kDropSize = 5;
constexpr uint32_t kSlots = 8;

// A 32-bit counter hash: Wellons' "lowbias32" mixer (hash-prospector; bias 0.17 against an ideal
// 32-bit permutation), applied twice with a half of the key before each. Integer multiplies of
// 32 bits, so a loop of them vectorises (SSE2 and AVX2 alike).
template <class U>
inline U Mix32(U x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
template <class U>
inline U Hash32(const WeatherKey& key, U counter) {
  return Mix32(Mix32(counter ^ key.k0) ^ key.k1);
}
// The top 24 bits as a uniform in [0, 1), and in (0, 1] (safe under a log).
template <class U>
inline auto Uniform24(U h) {
  return lidar_detail::ToFloat(lidar_detail::ToSigned(h >> 8)) * 0x1.0p-24f;
}
template <class U>
inline auto OpenUniform24(U h) {
  return lidar_detail::ToFloat(lidar_detail::ToSigned(h >> 8) + 1) * 0x1.0p-24f;
}

// Principal branch of Lambert's W for x >= 0 (w e^w = x), Halley's iteration.
double LambertW0(double x) {
  double w = x < 1.0 ? x * (1.0 - x) : std::log(x) - std::log(std::log(x) + 1.0);
  if (x < 1.0) w = std::max(w, 0.0);
  for (int i = 0; i < 50; ++i) {
    const double e = std::exp(w);
    const double f = w * e - x;
    const double step = f / (e * (w + 1.0) - (w + 2.0) * f / (2.0 * w + 2.0));
    w -= step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(w))) break;
  }
  return w;
}

}  // namespace

double FogExtinctionPerM(double visibility_m) {
  return visibility_m > 0.0 ? kKoschmieder / visibility_m : 0.0;
}

double RainExtinctionPerM(double rain_mm_per_h, double coefficient) {
  return rain_mm_per_h > 0.0 ? coefficient * std::pow(rain_mm_per_h, 0.6) : 0.0;
}

double WeatherExtinctionPerM(const WeatherConfig& weather) {
  return FogExtinctionPerM(weather.fog_visibility_m) +
         RainExtinctionPerM(weather.rain_mm_per_h, weather.rain_extinction_coefficient);
}

double TwoWayTransmission(double alpha_per_m, double range_m) {
  return std::exp(-2.0 * alpha_per_m * range_m);
}

double ReceivedPower(double reflectivity, double cos_incidence, double range_m,
                     double alpha_per_m) {
  return reflectivity * cos_incidence * TwoWayTransmission(alpha_per_m, range_m) /
         (range_m * range_m);
}

double DetectionThreshold(const MaterialsConfig& materials) {
  return materials.reference_reflectivity /
         (materials.reference_range_m * materials.reference_range_m);
}

double MaxDetectableRange(double reflectivity, double cos_incidence, double alpha_per_m,
                          double p_min) {
  const double k = std::sqrt(reflectivity * cos_incidence / p_min);  // r e^(alpha r) = k
  if (alpha_per_m <= 0.0) return k;
  return LambertW0(alpha_per_m * k) / alpha_per_m;
}

double FogBackscatterPerMSr(double visibility_m) {
  return visibility_m > 0.0 ? kHahnerBetaTimesMor / visibility_m : 0.0;
}

double FogEchoMeanPower(const WeatherConfig& weather) {
  const double beta = FogBackscatterPerMSr(weather.fog_visibility_m);
  if (beta <= 0.0) return 0.0;
  const double cell_m = 0.5 * kSpeedOfLightMps * weather.pulse_half_width_ns * 1e-9;
  const double r = weather.fog_overlap_range_m;
  return kPi * beta * cell_m * TwoWayTransmission(WeatherExtinctionPerM(weather), r) / (r * r);
}

double FogFalseReturnProbability(const WeatherConfig& weather, double p_min) {
  const double mean = FogEchoMeanPower(weather);
  return mean > 0.0 ? std::exp(-p_min / mean) : 0.0;
}

double MarshallPalmerSlopePerMm(double rain_mm_per_h) {
  return 4.1 * std::pow(rain_mm_per_h, -0.21);
}

ReturnModel::ReturnModel(const WeatherConfig& weather, const MaterialsConfig& materials,
                         double min_range_m, double max_range_m, double legacy_attenuation_per_m)
    : min_range_m_(min_range_m),
      alpha_per_m_(WeatherExtinctionPerM(weather)),
      p_min_(DetectionThreshold(materials)) {
  for (size_t v = 0; v < intensity_levels_.size(); ++v)
    intensity_levels_[v] = static_cast<float>(static_cast<double>(v) / 255.0);
  lanes_.minus_two_alpha_per_m = static_cast<float>(-2.0 * alpha_per_m_);
  lanes_.minus_legacy_attenuation_per_m = static_cast<float>(-legacy_attenuation_per_m);
  lanes_.p_min = static_cast<float>(p_min_);
  lanes_.reference_reflectivity = static_cast<float>(materials.reference_reflectivity);
  lanes_.max_range_m = static_cast<float>(max_range_m);
  lanes_.materials = materials.enabled;
  lanes_.fog_overlap_range_m = static_cast<float>(weather.fog_overlap_range_m);
  lanes_.beam_exit_m = static_cast<float>(weather.beam_exit_diameter_m);
  lanes_.beam_divergence_rad = static_cast<float>(weather.beam_divergence_rad);
  lanes_.drop_d_min_per_m2 = static_cast<float>(1000.0 * std::sqrt(p_min_ / kDropReflectivity));
  if (!weather.false_returns) return;
  if (weather.fog_visibility_m > 0.0 && weather.fog_overlap_range_m >= min_range_m &&
      weather.fog_overlap_range_m < max_range_m) {
    fog_mean_power_ = FogEchoMeanPower(weather);
    fog_probability_ = FogFalseReturnProbability(weather, p_min_);
    lanes_.fog_mean_power = static_cast<float>(fog_mean_power_);
    lanes_.fog_probability = static_cast<float>(fog_probability_);
  }
  if (weather.rain_mm_per_h <= 0.0) return;
  // Detectable drops per metre of beam: a drop of diameter D at range R intercepts (D / w)^2 of
  // the beam (w = w0 + theta R) and returns P = rho_w (D / w)^2 / R^2, so D >= D_min(R) =
  // w R sqrt(P_min / rho_w); Marshall-Palmer drops above D_min number (N0 / Lambda)
  // exp(-Lambda D_min) per m^3, in the beam's cross-section pi w^2 / 4.
  drop_slope_per_mm_ = MarshallPalmerSlopePerMm(weather.rain_mm_per_h);
  const auto per_m = [&](double r) {
    const double w = weather.beam_exit_diameter_m + weather.beam_divergence_rad * r;
    const double d_min_mm = 1000.0 * w * r * std::sqrt(p_min_ / kDropReflectivity);
    return 0.25 * kPi * w * w * kMarshallPalmerN0 / drop_slope_per_mm_ *
           std::exp(-drop_slope_per_mm_ * d_min_mm);
  };
  const double end = std::min(max_range_m, kDropTableEndM);
  drop_count_.push_back(0.0);
  for (double r = min_range_m; r < end; r += drop_step_m_) {  // trapezoids
    drop_count_.push_back(drop_count_.back() +
                          0.5 * drop_step_m_ * (per_m(r) + per_m(r + drop_step_m_)));
  }
  // DropRange's table: the range where the expected count reaches each of its steps, by the
  // forward table's linear interpolation.
  const double total = drop_count_.back();
  drop_range_by_count_.resize(kDropInverseSteps + 1);
  size_t k = 1;
  for (int j = 0; j <= kDropInverseSteps; ++j) {
    const double target = total * j / kDropInverseSteps;
    while (k + 1 < drop_count_.size() && drop_count_[k] < target) ++k;
    const double f = std::clamp(
        (target - drop_count_[k - 1]) / std::max(1e-300, drop_count_[k] - drop_count_[k - 1]), 0.0,
        1.0);
    drop_range_by_count_[static_cast<size_t>(j)] =
        static_cast<float>(min_range_m + (static_cast<double>(k - 1) + f) * drop_step_m_);
  }
  lanes_.drop_count_max = static_cast<float>(total);
  lanes_.drop_slope_per_mm = static_cast<float>(drop_slope_per_mm_);
}

double ReturnModel::ExpectedDrops(double range_m) const {
  if (drop_count_.empty() || range_m <= min_range_m_) return 0.0;
  const double k = (range_m - min_range_m_) / drop_step_m_;
  const auto i = static_cast<size_t>(k);
  if (i + 1 >= drop_count_.size()) return drop_count_.back();
  const double f = k - static_cast<double>(i);
  return drop_count_[i] + f * (drop_count_[i + 1] - drop_count_[i]);
}

float ReturnModel::DropRange(float expected) const {
  const float x = DropIndex(expected);
  const int j = DropEntry(x);
  const float f = x - static_cast<float>(j);
  const float a = DropTableEntry(j);
  return a + f * (DropTableEntry(j + 1) - a);
}

WeatherKey WeatherKeyOf(const core::CounterRng& rng) {
  const uint64_t bits = rng.Bits(0);
  return {static_cast<uint32_t>(bits), static_cast<uint32_t>(bits >> 32)};
}

// The weather model over one packet, eight lanes at a time in GCC's vector types (selects on
// lane masks, no branch): every lane's surface echo, fog echo and drop draw; the lanes' range
// noise scales; the drops of the lanes whose draw puts one along the ray (the table read lane
// by lane); the strongest echo of every lane. Inlined into both instruction sets' builds.
namespace {
// Lanes [i0, i0 + 8) of one of a packet's arrays as a vector, and back.
template <class Lanes, class T>
[[gnu::always_inline]] inline Lanes LoadLanes(const T* array, int i0) {
  Lanes lanes;
  std::memcpy(&lanes, array + i0, sizeof lanes);
  return lanes;
}
template <class T, class Lanes>
[[gnu::always_inline]] inline void StoreLanes(T* array, int i0, const Lanes& lanes) {
  std::memcpy(array + i0, &lanes, sizeof lanes);
}

[[gnu::always_inline]] inline void EvaluateWeatherLanes(const ReturnModel& model,
                                                        const WeatherKey& key, WeatherRays& rays) {
  using lidar_detail::ExpNonPositive;
  using lidar_detail::Floats8;
  using lidar_detail::Ints8;
  using lidar_detail::LogPositive;
  using lidar_detail::Uints8;
  const ReturnModel::WeatherLanes m = model.weather_lanes();  // a copy: no aliasing with rays
  constexpr int n = WeatherRays::kLanes;
  alignas(64) float surface_power[n], echo_power[n], echo_range[n], drop_expected[n], limit[n];
  alignas(64) float transmission[n];
  alignas(64) int32_t surface[n];
  for (int i0 = 0; i0 < n; i0 += 8) {
    const Floats8 zero{};
    const Uints8 base = LoadLanes<Uints8>(rays.ray, i0) * kSlots;
    const Ints8 active_flag = LoadLanes<Ints8>(rays.active, i0);
    const Ints8 active = active_flag != 0;
    const Ints8 hit = (active_flag & LoadLanes<Ints8>(rays.hit, i0)) != 0;
    const Floats8 r = hit ? LoadLanes<Floats8>(rays.range_m, i0) : zero + 1.0f;
    const Floats8 lane_limit = hit ? r : zero + m.max_range_m;
    StoreLanes(limit, i0, lane_limit);
    // The surface: P = rho cos(theta) exp(-2 alpha r) / r^2, detected from P_min on.
    const Floats8 through = hit ? ExpNonPositive(m.minus_two_alpha_per_m * r) : zero;
    StoreLanes(transmission, i0, through);
    const Floats8 rho =
        m.materials ? LoadLanes<Floats8>(rays.reflectivity, i0) : zero + m.reference_reflectivity;
    const Floats8 power = rho * LoadLanes<Floats8>(rays.cos_incidence, i0) * through / (r * r);
    const Ints8 detected = hit & (power >= m.p_min);
    StoreLanes(surface, i0, detected & 1);
    StoreLanes(surface_power, i0, detected ? power : zero);
    // The fog: an echo with probability exp(-P_min / P_fog), of power P_min + Exp(P_fog)
    // (speckle), at R_o + Gamma(2) x 10 / 22 m, shown only in front of the surface.
    const Ints8 fog = Uniform24(Hash32(key, base + kFogDetect)) < m.fog_probability;
    const Floats8 fog_power =
        m.p_min - m.fog_mean_power * LogPositive(OpenUniform24(Hash32(key, base + kFogPower)));
    const Floats8 fog_range =
        m.fog_overlap_range_m - static_cast<float>(kFogRangeScaleM) *
                                    LogPositive(OpenUniform24(Hash32(key, base + kFogRangeA)) *
                                                OpenUniform24(Hash32(key, base + kFogRangeB)));
    StoreLanes(echo_power, i0, (active & fog & (fog_range < lane_limit)) ? fog_power : zero);
    StoreLanes(echo_range, i0, fog_range);
    // The drops: the first detectable one lies where the expected count N(R) reaches -ln(v);
    // there is one along the ray when that is below N at the ray's end.
    StoreLanes(drop_expected, i0, -LogPositive(OpenUniform24(Hash32(key, base + kDrop))));
  }
  // Range noise sigma_0 / sqrt(T), at most 10 sigma_0 (a plain loop: it vectorises).
  for (int i = 0; i < n; ++i) {
    const float scale = 1.0f / __builtin_sqrtf(transmission[i] > 0.0f ? transmission[i] : 1e-30f);
    rays.noise_scale[i] = scale < kMaxNoiseScale ? scale : kMaxNoiseScale;
  }
  if (m.drop_count_max > 0.0f) {
    // The drops of the lanes whose draw puts one along the ray: DropRange's table look-up lane
    // by lane (a gather; the other lanes read entry 0), the rest in vectors as above.
    alignas(64) float table_lo[n], table_hi[n], table_f[n];
    alignas(64) int32_t candidate[n];
    for (int i = 0; i < n; ++i) {
      const bool drop = (rays.active[i] != 0) & (drop_expected[i] < m.drop_count_max);
      candidate[i] = drop ? -1 : 0;
      const float x = drop ? model.DropIndex(drop_expected[i]) : 0.0f;
      const int j = model.DropEntry(x);
      table_f[i] = x - static_cast<float>(j);
      table_lo[i] = model.DropTableEntry(j);
      table_hi[i] = model.DropTableEntry(j + 1);
    }
    for (int i0 = 0; i0 < n; i0 += 8) {
      const Floats8 lo = LoadLanes<Floats8>(table_lo, i0);
      const Floats8 range =
          lo + LoadLanes<Floats8>(table_f, i0) * (LoadLanes<Floats8>(table_hi, i0) - lo);
      // Its size beyond D_min(R) = w R 1000 sqrt(P_min / rho_w) is exponential with the
      // Marshall-Palmer slope (memoryless); P = P_min (D / D_min)^2, at most rho_w / R^2 (a
      // drop that fills the beam).
      const Floats8 d_min_mm =
          (m.beam_exit_m + m.beam_divergence_rad * range) * range * m.drop_d_min_per_m2;
      const Uints8 base = LoadLanes<Uints8>(rays.ray, i0) * kSlots;
      const Floats8 d_mm = d_min_mm - LogPositive(OpenUniform24(Hash32(key, base + kDropSize))) /
                                          m.drop_slope_per_mm;
      const Floats8 ratio = d_mm / d_min_mm;
      const Floats8 full = static_cast<float>(kDropReflectivity) / (range * range);
      const Floats8 drop_power = m.p_min * ratio * ratio;
      const Floats8 power = drop_power < full ? drop_power : full;  // std::min(full, P)
      const Floats8 echo = LoadLanes<Floats8>(echo_power, i0);
      // In front of the surface, and the stronger of the fog's and the drop's.
      const Ints8 shows = LoadLanes<Ints8>(candidate, i0) &
                          (range < LoadLanes<Floats8>(limit, i0)) & (power > echo);
      StoreLanes(echo_power, i0, shows ? power : echo);
      StoreLanes(echo_range, i0, shows ? range : LoadLanes<Floats8>(echo_range, i0));
    }
  }
  // The strongest echo shows (the HDL-64E's strongest-return mode, as in Hahner et al.).
  for (int i0 = 0; i0 < n; i0 += 8) {
    const Floats8 echo = LoadLanes<Floats8>(echo_power, i0),
                  mine = LoadLanes<Floats8>(surface_power, i0);
    const Ints8 weather = echo > mine;
    const Floats8 power = weather ? echo : mine;
    const Floats8 range =
        weather ? LoadLanes<Floats8>(echo_range, i0) : LoadLanes<Floats8>(rays.range_m, i0);
    StoreLanes(
        rays.kind, i0,
        weather ? Ints8{} + static_cast<int32_t>(RayReturn::Kind::kWeather)
                : LoadLanes<Ints8>(surface, i0) * static_cast<int32_t>(RayReturn::Kind::kSurface));
    StoreLanes(rays.out_range_m, i0, range);
    // Velodyne's calibrated reflectivity: 100 P r^2 in 8 bits, reported / 255 (a float
    // division gives every level's float as the clear-air model's double one does).
    const Floats8 x = 100.0f * power * range * range;
    const Floats8 level =
        lidar_detail::ToFloat(lidar_detail::Truncate((x < 255.0f ? x : Floats8{} + 255.0f) + 0.5f));
    Floats8 intensity = level / 255.0f;
    if (!m.materials) {  // a surface keeps CARLA's intensity, attenuated by the weather
      const Floats8 surface_range = LoadLanes<Floats8>(rays.range_m, i0);
      const Floats8 legacy = LoadLanes<Floats8>(rays.cos_incidence, i0) *
                             ExpNonPositive(m.minus_legacy_attenuation_per_m * surface_range) *
                             LoadLanes<Floats8>(transmission, i0);
      intensity = weather ? intensity : legacy;
    }
    StoreLanes(rays.intensity, i0, intensity);
    // A drawn range has no noise.
    StoreLanes(rays.noise_scale, i0,
               weather ? Floats8{} : LoadLanes<Floats8>(rays.noise_scale, i0));
  }
}

[[gnu::target("avx2")]] void EvaluateWeatherAvx2Build(const ReturnModel& model,
                                                      const WeatherKey& key, WeatherRays& rays) {
  EvaluateWeatherLanes(model, key, rays);
}
bool HasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
}  // namespace

void ReturnModel::EvaluateWeatherPortable(const WeatherKey& key, WeatherRays& rays) const {
  EvaluateWeatherLanes(*this, key, rays);
}

bool ReturnModel::EvaluateWeatherAvx2(const WeatherKey& key, WeatherRays& rays) const {
  if (!HasAvx2()) return false;
  EvaluateWeatherAvx2Build(*this, key, rays);
  return true;
}

void ReturnModel::EvaluateWeather(const WeatherKey& key, WeatherRays& rays) const {
  if (!EvaluateWeatherAvx2(key, rays)) EvaluateWeatherPortable(key, rays);
}

}  // namespace jointsim::sim
