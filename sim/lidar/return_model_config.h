#pragma once
// The parameters of the lidar's return model (return_model.h): the weather the beams cross
// (`lidar.weather`) and the materials they hit (`lidar.materials`). Defaults: clear air, and the
// HDL-64E's detection threshold from its data sheet.

namespace jointsim::sim {

/// `lidar.weather`. Both zero (the default) is clear air: no extinction, no false returns.
struct WeatherConfig {
  double fog_visibility_m = 0.0;  ///< meteorological visibility V; 0: no fog
  double rain_mm_per_h = 0.0;     ///< rain rate; 0: no rain
  /// a in the rain extinction a R^0.6 (Goodin et al. 2019: 0.01, per m with R in mm/h). Note:
  /// that puts 10 mm/h at the extinction of a 98 m fog, several times what rain visibility
  /// observations suggest; kept as published, adjustable here.
  double rain_extinction_coefficient = 0.01;
  /// Fog backscatter and rain-drop returns (labelled `weather`); false keeps the extinction only.
  bool false_returns = true;
  // The sensor's receiver, for the fog backscatter (Hahner et al. 2021, eq. 6-12 there).
  double pulse_half_width_ns = 5.0;  ///< HDL-64E class pulses: a 0.75 m range cell c tau / 2
  /// Range where the receiver's field of view has fully taken in the beam (biaxial optics);
  /// nearer, the backscatter is not seen. The fog returns peak there.
  double fog_overlap_range_m = 3.0;
  // The beam, for the rain drops it meets (Marshall-Palmer drops, LISA-style counting).
  double beam_exit_diameter_m = 0.01;  ///< at the window
  double beam_divergence_rad = 0.002;  ///< full angle
};

/// `lidar.materials.reflectivity`: reflectivity at 905 nm per surface class, Lambertian-equivalent
/// (a surface of reflectivity rho returns rho / pi of the incident power per steradian along its
/// normal); diffuse surfaces in (0, 1], the retro-reflectors (tail lights, plates) above 1.
/// The defaults and their sources:
///  [V]  Velodyne HDL-64E S2/S3 data sheet: range "50 m for pavement (~0.10 reflectivity),
///       120 m for cars and foliage (~0.80)" -- the asphalt value and the detection threshold.
///  [E]  ECOSTRESS / ASTER spectral library (Baldridge et al. 2009, Remote Sens. Environ.
///       113:711; Meerdink et al. 2019): construction asphalt 0.08-0.12, concrete 0.3-0.4,
///       red brick 0.35-0.5, green vegetation's near-infrared plateau 0.45-0.55 at 0.9 um.
///  [F]  Fresnel reflectance at normal incidence, ((n - 1) / (n + 1))^2: 0.04 for glass
///       (n = 1.5); the rest of the beam passes through a window (~85 % each way at 905 nm)
///       and returns from the cabin behind it. The meshes have no cabin, so a window face
///       stands in for it: 0.04 + 0.85^2 x 0.25 (seats and dashboard, dark-grey fabric and
///       plastic) ~ 0.22, at the window's range (the cabin is ~0.5 m further).
///  [R]  Retro-reflectors return far more than a white Lambertian panel back towards the
///       source: Velodyne's and RoboSense's calibrated reflectivity reserves 101..255 for them
///       (diffuse 0..100); effective values above 1 put tail-light reflectors (ECE R3) and
///       licence-plate sheeting (DIN 74069 / ISO 7591) into that band.
///  [P]  Automotive paint at 905 nm: carbon-black paints absorb the near infrared (a few %),
///       white and light metallic paints return most of it, red pigments are bright in the near
///       infrared. The per-colour numbers are our representative values within those bounds,
///       not a measurement.
struct ReflectivityTable {
  // Static geometry, by semantic class (sim/town/town.h).
  double road = 0.10;        ///< [V], [E] asphalt
  double sidewalk = 0.30;    ///< [E] concrete sidewalks, curbs
  double ground = 0.30;      ///< [E] soil and grass verges between the roads
  double building = 0.35;    ///< [E] brick and plaster facades
  double fence = 0.40;       ///< [E] weathered wood
  double pole = 0.25;        ///< [E] painted / galvanised steel
  double vegetation = 0.50;  ///< [E]
  double other = 0.20;       ///< any other class
  // Vehicle parts (sim/vehicle/vehicle_mesh.h); the body takes its paint's.
  double glass = 0.22;      ///< [F] the cabin seen through the window
  double tyre = 0.03;       ///< [P] carbon-black rubber
  double tail_light = 2.0;  ///< [R] retro-reflector
  double plate = 4.0;       ///< [R] retro-reflective sheeting
  // Body paint, by colour (sim/lidar/materials.h).
  double paint_white = 0.75;   ///< [P]
  double paint_black = 0.05;   ///< [P]
  double paint_grey = 0.30;    ///< [P]
  double paint_silver = 0.55;  ///< [P]
  double paint_blue = 0.20;    ///< [P]
  double paint_red = 0.50;     ///< [P]
  double paint_other = 0.35;   ///< [P] brown, beige, green, yellow, ...
};

/// `lidar.materials`: received power from each surface's reflectivity (materials.h); returns
/// below the detector's threshold are lost. Off: CARLA's cos(incidence) exp(-a r) intensity of
/// LidarConfig::attenuation_per_m, every return kept (the idealised sensor).
struct MaterialsConfig {
  bool enabled = true;
  /// The detection threshold: a Lambertian target of reference_reflectivity at normal incidence
  /// is detected out to reference_range_m in clear air. The HDL-64E data sheet gives two such
  /// points, "50 m for pavement (~0.10)" (P_min = 4.0e-5 / m^2) and "120 m for cars and foliage
  /// (~0.80)" (5.6e-5); the pavement point is taken, the dim targets being the ones that
  /// decide what vanishes.
  double reference_reflectivity = 0.10;
  double reference_range_m = 50.0;
  ReflectivityTable reflectivity;  ///< each surface class's rho
};

}  // namespace jointsim::sim
