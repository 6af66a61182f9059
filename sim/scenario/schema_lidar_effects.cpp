// Field lists of the lidar's return model: `lidar.weather` and `lidar.materials`
// (sim/lidar/return_model_config.h; the model in sim/lidar/return_model.h).

#include "sim/lidar/lidar_config.h"
#include "sim/scenario/schema.h"

namespace jointsim::sim::schema {

const Schema& WeatherSchema() {
  using W = WeatherConfig;
  static const Schema schema = MakeSchema<W>(
      "WeatherConfig",
      {Number("fog_visibility_m", &W::fog_visibility_m, In(0, 100000),
              "fog: meteorological visibility V (extinction 3.912 / V, Koschmieder); 0: no fog, m"),
       Number("rain_mm_per_h", &W::rain_mm_per_h, In(0, 500),
              "rain rate (extinction 0.01 R^0.6 per m, Goodin et al. 2019); 0: no rain, mm/h"),
       Number("rain_extinction_coefficient", &W::rain_extinction_coefficient, In(0, 1),
              "a in the rain extinction a R^0.6 (Goodin et al. 2019: 0.01), 1/m"),
       Bool("false_returns", &W::false_returns,
            "fog backscatter and rain-drop returns (semantic `weather`); false: extinction only"),
       Number("pulse_half_width_ns", &W::pulse_half_width_ns, InOpenClosed(0, 1000),
              "laser pulse half-power width: the fog echo's range cell c tau / 2, ns"),
       Number("fog_overlap_range_m", &W::fog_overlap_range_m, InOpenClosed(0, 100),
              "range where the receiver fully sees the beam: the fog echo's peak, m"),
       Number("beam_exit_diameter_m", &W::beam_exit_diameter_m, InOpenClosed(0, 1),
              "beam diameter at the window (rain drops in the beam), m"),
       Number("beam_divergence_rad", &W::beam_divergence_rad, In(0, 0.1),
              "beam full divergence angle, rad")});
  return schema;
}

const Schema& ReflectivitySchema() {
  using R = ReflectivityTable;
  // Diffuse surfaces return at most what a white Lambertian panel does; the retro-reflectors
  // more, up to Velodyne's 255 (2.55) and beyond (the 8-bit intensity saturates there).
  const Range diffuse = InOpenClosed(0, 1);
  const Range retro = InOpenClosed(0, 10);
  static const Schema schema = MakeSchema<R>(
      "ReflectivityTable",
      {Number("road", &R::road, diffuse, "asphalt (HDL-64E data sheet: ~0.10), 1"),
       Number("sidewalk", &R::sidewalk, diffuse, "concrete sidewalks and curbs, 1"),
       Number("ground", &R::ground, diffuse, "soil and grass verges, 1"),
       Number("building", &R::building, diffuse, "brick and plaster facades, 1"),
       Number("fence", &R::fence, diffuse, "weathered wood, 1"),
       Number("pole", &R::pole, diffuse, "painted / galvanised steel, 1"),
       Number("vegetation", &R::vegetation, diffuse, "foliage's near-infrared plateau, 1"),
       Number("other", &R::other, diffuse, "static geometry of any other class, 1"),
       Number("glass", &R::glass, diffuse,
              "vehicle windows: Fresnel 0.04 plus the cabin seen through them, 1"),
       Number("tyre", &R::tyre, diffuse, "carbon-black rubber, 1"),
       Number("tail_light", &R::tail_light, retro,
              "tail-light reflectors (ECE R3): a retro-reflector returns more towards the "
              "source than a white Lambertian panel, so above 1 by design, 1"),
       Number("plate", &R::plate, retro,
              "licence-plate sheeting: retro-reflective, above 1 by design as tail_light, 1"),
       Number("paint_white", &R::paint_white, diffuse, "white body paint, 1"),
       Number("paint_black", &R::paint_black, diffuse,
              "black body paint (carbon black absorbs the near infrared), 1"),
       Number("paint_grey", &R::paint_grey, diffuse, "grey body paint, 1"),
       Number("paint_silver", &R::paint_silver, diffuse, "silver body paint, 1"),
       Number("paint_blue", &R::paint_blue, diffuse, "blue body paint, 1"),
       Number("paint_red", &R::paint_red, diffuse, "red body paint, 1"),
       Number("paint_other", &R::paint_other, diffuse,
              "body paint of the other colours (brown, beige, green, ...), 1")});
  return schema;
}

const Schema& MaterialsSchema() {
  using M = MaterialsConfig;
  static const Schema schema = MakeSchema<M>(
      "MaterialsConfig",
      {Bool("enabled", &M::enabled,
            "reflectivity per surface class, received power rho cos / r^2, returns below the "
            "detection threshold lost; false: CARLA's cos(incidence) exp(-a r) intensity"),
       Number("reference_reflectivity", &M::reference_reflectivity, InOpenClosed(0, 10),
              "detection threshold: a target of this reflectivity at normal incidence ..., 1"),
       Number("reference_range_m", &M::reference_range_m, InOpenClosed(0, 10000),
              "... is detected out to this range in clear air (HDL-64E: 0.10 at 50 m), m"),
       Section("reflectivity", &M::reflectivity, ReflectivitySchema(),
               "reflectivity at 905 nm per surface class (Lambertian-equivalent): diffuse "
               "classes in (0, 1], the retro-reflectors tail_light and plate in (0, 10]")});
  return schema;
}

}  // namespace jointsim::sim::schema
