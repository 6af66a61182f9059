#include "perception/lshape.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/pose2.h"

namespace jointsim::perception {

namespace {

constexpr double kDegToRad = core::kPi / 180.0;

double Variance(const std::vector<double>& values, const std::vector<double>& other,
                bool take_smaller) {
  // Mean and variance over the entries where values < other (take_smaller) or values <= other.
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    const bool in = take_smaller ? values[i] < other[i] : values[i] <= other[i];
    if (!in) continue;
    sum += values[i];
    sum2 += values[i] * values[i];
    ++n;
  }
  if (n < 2) return 0.0;
  const double mean = sum / n;
  return std::max(0.0, sum2 / n - mean * mean);
}

// Distances of each point to the nearer of the two edges along one axis (Zhang et al. 2017:
// the edge whose distance vector is shorter is the one the sensor saw).
void EdgeDistances(std::vector<double>& c) {
  const auto [lo_it, hi_it] = std::minmax_element(c.begin(), c.end());
  const double lo = *lo_it, hi = *hi_it;
  double to_lo = 0.0, to_hi = 0.0;
  for (const double v : c) {
    to_lo += (v - lo) * (v - lo);
    to_hi += (hi - v) * (hi - v);
  }
  const bool use_lo = to_lo <= to_hi;
  for (double& v : c) v = use_lo ? v - lo : hi - v;
}

void EdgeDistancesAt(const Points2d& points, double theta, LShapeWorkspace& ws) {
  const double c = std::cos(theta), s = std::sin(theta);
  ws.c1.resize(points.size());
  ws.c2.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    ws.c1[i] = c * points[i].x() + s * points[i].y();   // projection on e1
    ws.c2[i] = -s * points[i].x() + c * points[i].y();  // projection on e2
  }
  EdgeDistances(ws.c1);
  EdgeDistances(ws.c2);
}

double Score(const Points2d& points, double theta, const LShapeConfig& config,
             LShapeWorkspace& ws) {
  EdgeDistancesAt(points, theta, ws);
  if (config.criterion == LShapeCriterion::kCloseness) {
    double beta = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      beta += 1.0 / std::max(std::min(ws.c1[i], ws.c2[i]), config.closeness_d0_m);
    }
    return beta;
  }
  // Variance criterion: each point belongs to the edge it is closer to.
  return -Variance(ws.c1, ws.c2, true) - Variance(ws.c2, ws.c1, false);
}

// ws.band = the points within band_m of the boundary of their convex hull (ws.hull); `points`
// is sorted in place.
void HullBand(Points2d& points, double band_m, LShapeWorkspace& ws) {
  ConvexHull(points, ws.hull);
  ws.band.clear();
  const size_t h = ws.hull.size();
  if (h < 3 || band_m <= 0.0) {
    ws.band = ws.hull;
    return;
  }
  for (const Eigen::Vector2d& p : points) {
    for (size_t e = 0; e < h; ++e) {
      const Eigen::Vector2d& a = ws.hull[e];
      const Eigen::Vector2d& b = ws.hull[(e + 1) % h];
      const double length = (b - a).norm();
      // Inside a counter-clockwise hull, Cross(a, b, p) / |ab| is the distance to edge ab's line.
      if (length > 0.0 && Cross(a, b, p) <= band_m * length) {
        ws.band.push_back(p);
        break;
      }
    }
  }
}

}  // namespace

double SearchHeading(const Points2d& points, const LShapeConfig& config, LShapeWorkspace& ws) {
  double best_theta = 0.0;
  double best_score = -std::numeric_limits<double>::infinity();
  const int coarse = std::max(1, static_cast<int>(std::lround(90.0 / config.coarse_step_deg)));
  for (int k = 0; k < coarse; ++k) {
    const double theta = k * config.coarse_step_deg * kDegToRad;
    const double score = Score(points, theta, config, ws);
    if (score > best_score) {
      best_score = score;
      best_theta = theta;
    }
  }
  const double centre = best_theta;
  const int fine = static_cast<int>(std::lround(config.coarse_step_deg / config.fine_step_deg));
  for (int k = -fine; k <= fine; ++k) {
    if (k == 0) continue;
    const double theta = centre + k * config.fine_step_deg * kDegToRad;
    const double score = Score(points, theta, config, ws);
    if (score > best_score) {
      best_score = score;
      best_theta = theta;
    }
  }
  // Back into [0, pi/2): a rectangle's heading repeats every quarter turn.
  best_theta = std::fmod(best_theta + 0.5 * core::kPi, 0.5 * core::kPi);
  return best_theta;
}

double RefineHeading(const Points2d& points, double theta, const LShapeConfig& config,
                     LShapeWorkspace& ws) {
  if (config.refine_band_m <= 0.0 || points.size() < 3) return theta;
  EdgeDistancesAt(points, theta, ws);
  // Scatter of each edge's points: a = near an edge normal to e1, b = near one normal to e2.
  Eigen::Vector2d sum_a = Eigen::Vector2d::Zero(), sum_b = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sq_a = Eigen::Matrix2d::Zero(), sq_b = Eigen::Matrix2d::Zero();
  int n_a = 0, n_b = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& p = points[i];
    if (ws.c1[i] < ws.c2[i] && ws.c1[i] <= config.refine_band_m) {
      sum_a += p;
      sq_a += p * p.transpose();
      ++n_a;
    } else if (ws.c2[i] <= ws.c1[i] && ws.c2[i] <= config.refine_band_m) {
      sum_b += p;
      sq_b += p * p.transpose();
      ++n_b;
    }
  }
  if (n_a + n_b < 3) return theta;
  const auto scatter = [](const Eigen::Vector2d& sum, const Eigen::Matrix2d& sq, int n) {
    return n > 0 ? Eigen::Matrix2d(sq - sum * sum.transpose() / n) : Eigen::Matrix2d::Zero();
  };
  // Residuals e1 . (p - mean_a) and e2 . (p - mean_b) with e2 = R e1 (R a quarter turn):
  // minimise e1' (C_a + R' C_b R) e1, the eigenvector of the smaller eigenvalue.
  const Eigen::Matrix2d c_a = scatter(sum_a, sq_a, n_a), c_b = scatter(sum_b, sq_b, n_b);
  Eigen::Matrix2d r;
  r << 0.0, -1.0, 1.0, 0.0;
  const Eigen::Matrix2d m = c_a + r.transpose() * c_b * r;
  const double major = 0.5 * std::atan2(2.0 * m(0, 1), m(0, 0) - m(1, 1));
  double refined = major + 0.5 * core::kPi;  // the direction of the smaller eigenvalue
  // The representative of refined + k pi/2 nearest theta.
  refined = theta + std::remainder(refined - theta, 0.5 * core::kPi);
  if (std::abs(refined - theta) > config.refine_max_step_deg * kDegToRad) return theta;
  return std::fmod(refined + core::kPi, 0.5 * core::kPi);
}

core::OrientedBox AnchorBoxAtCorner(const core::OrientedBox& box, const Eigen::Vector2d& corner,
                                    double length_m, double width_m,
                                    const Eigen::Vector2d& sensor_xy) {
  const Eigen::Vector2d axis = box.axis(), normal = box.normal();
  const Eigen::Vector2d inward = box.centre - corner;
  const Eigen::Vector2d outward = corner - sensor_xy;
  constexpr double kNoExtentM = 0.05;
  const double a = inward.dot(axis), b = inward.dot(normal);
  const double s1 =
      std::abs(a) > kNoExtentM ? std::copysign(1.0, a) : std::copysign(1.0, outward.dot(axis));
  const double s2 =
      std::abs(b) > kNoExtentM ? std::copysign(1.0, b) : std::copysign(1.0, outward.dot(normal));
  core::OrientedBox out = box;
  out.length_m = length_m;
  out.width_m = width_m;
  out.centre = corner + 0.5 * s1 * length_m * axis + 0.5 * s2 * width_m * normal;
  return out;
}

BoxFit FitLShape(const Points3f& points, const int32_t* indices, int count,
                 const LShapeConfig& config, LShapeWorkspace& ws) {
  BoxFit fit;
  fit.num_points = count;
  ws.bev.clear();
  ws.low.clear();
  fit.z_min_m = std::numeric_limits<double>::infinity();
  fit.z_max_m = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3f& p = points[static_cast<size_t>(indices[k])];
    ws.bev.emplace_back(p.x(), p.y());
    fit.z_min_m = std::min(fit.z_min_m, static_cast<double>(p.z()));
    fit.z_max_m = std::max(fit.z_max_m, static_cast<double>(p.z()));
  }
  const double heading_z =
      std::max(config.heading_max_z_m, fit.z_min_m + config.heading_min_depth_m);
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3f& p = points[static_cast<size_t>(indices[k])];
    if (p.z() <= heading_z) ws.low.emplace_back(p.x(), p.y());
  }
  // The heading from the low points (or all), on their hull band; the extents from all points.
  const bool use_low = static_cast<int>(ws.low.size()) >= config.heading_min_points;
  Points2d& heading_points = use_low ? ws.low : ws.bev;
  if (config.use_convex_hull) {
    HullBand(heading_points, config.hull_band_m, ws);
  } else {
    ws.band = heading_points;
  }
  // The heading search scores at most max_scored_points of them (an even stride keeps both
  // edges represented).
  const Points2d& shape = ws.band;
  if (static_cast<int>(shape.size()) > config.max_scored_points) {
    const size_t stride = (shape.size() + static_cast<size_t>(config.max_scored_points) - 1) /
                          static_cast<size_t>(config.max_scored_points);
    ws.scored.clear();
    for (size_t i = 0; i < shape.size(); i += stride) ws.scored.push_back(shape[i]);
  } else {
    ws.scored = shape;
  }
  fit.num_hull_points = static_cast<int>(shape.size());
  const double theta = RefineHeading(ws.band, SearchHeading(ws.scored, config, ws), config, ws);

  // Rectangle from the extremes along the best axes (Zhang et al. 2017, Algorithm 1, 8-13).
  fit.heading_deg = theta / kDegToRad;
  const Eigen::Vector2d e1(std::cos(theta), std::sin(theta)), e2(-std::sin(theta), std::cos(theta));
  double lo1 = std::numeric_limits<double>::infinity(), hi1 = -lo1, lo2 = lo1, hi2 = -lo1;
  for (const Eigen::Vector2d& p : ws.bev) {
    lo1 = std::min(lo1, p.dot(e1));
    hi1 = std::max(hi1, p.dot(e1));
    lo2 = std::min(lo2, p.dot(e2));
    hi2 = std::max(hi2, p.dot(e2));
  }
  core::OrientedBox& obs = fit.observed;
  obs.centre = 0.5 * (lo1 + hi1) * e1 + 0.5 * (lo2 + hi2) * e2;
  const double extent1 = hi1 - lo1, extent2 = hi2 - lo2;
  if (extent1 >= extent2) {
    obs.yaw_rad = theta;
    obs.length_m = extent1;
    obs.width_m = extent2;
  } else {
    obs.yaw_rad = theta + 0.5 * core::kPi;
    obs.length_m = extent2;
    obs.width_m = extent1;
  }
  if (obs.yaw_rad > 0.5 * core::kPi) obs.yaw_rad -= core::kPi;  // (-pi/2, pi/2]

  // The corner the sensor saw: the one nearest to it.
  const auto corners = obs.Corners();
  fit.seen_corner = corners[0];
  for (const Eigen::Vector2d& c : corners) {
    if ((c - config.sensor_xy_ego).squaredNorm() <
        (fit.seen_corner - config.sensor_xy_ego).squaredNorm()) {
      fit.seen_corner = c;
    }
  }

  // A cluster no longer than a vehicle is wide shows a vehicle end-on (its rear or front,
  // perhaps with the trunk or hood and the roof behind): the length axis is the one nearer the
  // line of sight. (On the town's clouds this holds for 270 of 270 short clusters seen within
  // 30 deg of face-on.)
  core::OrientedBox oriented = obs;
  const Eigen::Vector2d sight = obs.centre - config.sensor_xy_ego;
  if (obs.length_m <= config.end_on_max_length_m &&
      std::abs(sight.dot(obs.axis())) < std::abs(sight.dot(obs.normal()))) {
    oriented.yaw_rad = obs.yaw_rad + (obs.yaw_rad > 0.0 ? -0.5 : 0.5) * core::kPi;
    oriented.length_m = obs.width_m;
    oriented.width_m = obs.length_m;
  }
  fit.box =
      AnchorBoxAtCorner(oriented, fit.seen_corner, std::max(oriented.length_m, config.min_length_m),
                        std::max(oriented.width_m, config.min_width_m), config.sensor_xy_ego);
  return fit;
}

}  // namespace jointsim::perception
