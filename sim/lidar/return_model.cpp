#include "sim/lidar/return_model.h"

#include <algorithm>
#include <cmath>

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

// Counters of one ray in the weather stream.
enum DrawSlot : uint64_t { kFogDetect = 0, kFogPower, kFogRangeA, kFogRangeB, kDrop, kDropSize };
constexpr uint64_t kSlots = 8;

double Draw(const core::CounterRng& rng, uint64_t ray, DrawSlot slot) {
  return rng.Uniform(ray * kSlots + slot);
}
double OpenDraw(const core::CounterRng& rng, uint64_t ray, DrawSlot slot) {
  return 1.0 - Draw(rng, ray, slot);  // (0, 1]: safe under a log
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
    : weather_(weather),
      materials_(materials),
      min_range_m_(min_range_m),
      max_range_m_(max_range_m),
      legacy_attenuation_per_m_(legacy_attenuation_per_m),
      alpha_per_m_(WeatherExtinctionPerM(weather)),
      p_min_(DetectionThreshold(materials)) {
  for (size_t v = 0; v < intensity_levels_.size(); ++v)
    intensity_levels_[v] = static_cast<float>(static_cast<double>(v) / 255.0);
  if (!weather.false_returns) return;
  if (weather.fog_visibility_m > 0.0 && weather.fog_overlap_range_m >= min_range_m &&
      weather.fog_overlap_range_m < max_range_m) {
    fog_mean_power_ = FogEchoMeanPower(weather);
    fog_probability_ = FogFalseReturnProbability(weather, p_min_);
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
  drop_probability_end_ = 1.0 - std::exp(-drop_count_.back());
}

double ReturnModel::ExpectedDrops(double range_m) const {
  if (drop_count_.empty() || range_m <= min_range_m_) return 0.0;
  const double k = (range_m - min_range_m_) / drop_step_m_;
  const auto i = static_cast<size_t>(k);
  if (i + 1 >= drop_count_.size()) return drop_count_.back();
  const double f = k - static_cast<double>(i);
  return drop_count_[i] + f * (drop_count_[i + 1] - drop_count_[i]);
}

ReturnModel::Echo ReturnModel::FogEcho(double limit_m, double floor_power,
                                       const core::CounterRng& rng, uint64_t ray) const {
  if (fog_probability_ <= 0.0 || Draw(rng, ray, kFogDetect) >= fog_probability_) return {};
  // Exponential (speckle) power conditioned on exceeding P_min: P_min + Exp(mean). An echo no
  // stronger than the surface's never shows, so its range is not drawn.
  const double power = p_min_ - fog_mean_power_ * std::log(OpenDraw(rng, ray, kFogPower));
  if (power <= floor_power) return {};
  const double range =
      weather_.fog_overlap_range_m -
      kFogRangeScaleM * std::log(OpenDraw(rng, ray, kFogRangeA) * OpenDraw(rng, ray, kFogRangeB));
  if (range >= limit_m) return {};  // the fog in front of the target only
  return {power, range};
}

ReturnModel::Echo ReturnModel::DropEcho(double limit_m, const core::CounterRng& rng,
                                        uint64_t ray) const {
  if (drop_count_.empty()) return {};
  // The first drop along the ray: P(before R) = 1 - exp(-N(R)); one draw gives both whether
  // there is one before the limit and where. Most rays have none, which needs no exponential:
  // 1 - exp(-N) <= N (computed within an ulp of 1), and N(R) is at most the table's last entry.
  const double u = Draw(rng, ray, kDrop);
  if (u >= drop_count_.back() + 1e-15) return {};
  const double expected = ExpectedDrops(limit_m);
  if (expected <= 0.0 || u >= expected + 1e-15) return {};
  const double probability =
      expected == drop_count_.back() ? drop_probability_end_ : 1.0 - std::exp(-expected);
  if (u >= probability) return {};
  const double target = -std::log1p(-u);
  // The first entry >= target (std::lower_bound's), searched from the sensor outwards in
  // doubling steps: detectable drops are near, so the answer is a few entries in.
  size_t hi = 1;
  while (hi < drop_count_.size() && drop_count_[hi] < target) hi *= 2;
  const auto it = std::lower_bound(
      drop_count_.begin() + static_cast<std::ptrdiff_t>(hi / 2),
      drop_count_.begin() + static_cast<std::ptrdiff_t>(std::min(hi, drop_count_.size() - 1) + 1),
      target);
  const auto k = static_cast<size_t>(std::max<std::ptrdiff_t>(1, it - drop_count_.begin()));
  const double f =
      (target - drop_count_[k - 1]) / std::max(1e-300, drop_count_[k] - drop_count_[k - 1]);
  const double range = min_range_m_ + (static_cast<double>(k - 1) + f) * drop_step_m_;
  // Its size beyond D_min is exponential with the Marshall-Palmer slope (memoryless).
  const double w = weather_.beam_exit_diameter_m + weather_.beam_divergence_rad * range;
  const double d_min_mm = 1000.0 * w * range * std::sqrt(p_min_ / kDropReflectivity);
  const double d_mm = d_min_mm - std::log(OpenDraw(rng, ray, kDropSize)) / drop_slope_per_mm_;
  // P = P_min (D / D_min)^2, at most a drop that fills the beam: rho_w / R^2.
  const double ratio = d_mm / d_min_mm;
  const double full = kDropReflectivity / (range * range);
  return {std::min(full, p_min_ * ratio * ratio), range};
}

void ReturnModel::AddWeatherEcho(bool hit, float range_m, double surface_power,
                                 const core::CounterRng& rng, uint64_t ray,
                                 RayReturn& out) const {
  // The strongest echo wins (the HDL-64E's strongest-return mode, as in Hahner et al.).
  const double limit = hit ? static_cast<double>(range_m) : max_range_m_;
  const double strongest_surface = out.kind == RayReturn::Kind::kSurface ? surface_power : 0.0;
  // A fog echo no stronger than the surface's loses to it whatever the drops do, so FogEcho may
  // skip it: the same cloud as drawing it.
  const Echo fog = FogEcho(limit, strongest_surface, rng, ray);
  const Echo drop = DropEcho(limit, rng, ray);
  const Echo& weather = fog.power >= drop.power ? fog : drop;
  if (weather.power > 0.0 && weather.power > strongest_surface) {
    out.kind = RayReturn::Kind::kWeather;
    out.range_m = static_cast<float>(weather.range_m);
    out.intensity = Intensity(weather.power, weather.range_m);
    out.noise_scale = 0.0f;  // the false return's range is already a draw
  }
}

}  // namespace jointsim::sim
