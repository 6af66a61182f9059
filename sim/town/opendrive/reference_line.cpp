#include "sim/town/opendrive/reference_line.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace jointsim::sim::opendrive {
namespace {

using Eigen::Vector2d;

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 8> kNodes = {
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kWeights = {
    0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

/// Integral of f over [0, b] by composite Gauss-Legendre on panels of at most panel_m.
template <typename R, typename F>
R Integrate(const F& f, double b, double panel_m, R sum) {
  const int panels = std::max(1, static_cast<int>(std::ceil(b / panel_m)));
  const double h = b / panels;
  for (int k = 0; k < panels; ++k) {
    const double mid = (k + 0.5) * h;
    for (size_t i = 0; i < kNodes.size(); ++i) sum += kWeights[i] * f(mid + 0.5 * h * kNodes[i]);
  }
  return R((0.5 * h) * sum);
}

Vector2d Rotate(double hdg, double u, double v) {
  const double c = std::cos(hdg), s = std::sin(hdg);
  return {c * u - s * v, s * u + c * v};
}

RefPoint Spiral(const Geometry& g, double ds) {
  const double rate = g.length_m > 0.0 ? (g.curv_end - g.curv_start) / g.length_m : 0.0;
  const auto heading = [&](double u) { return g.hdg_rad + u * (g.curv_start + 0.5 * rate * u); };
  const Vector2d d =
      Integrate([&](double u) { return Vector2d(std::cos(heading(u)), std::sin(heading(u))); }, ds,
                2.0, Vector2d(0.0, 0.0));
  return {Vector2d(g.x, g.y) + d, heading(ds)};
}

RefPoint Poly3(const Geometry& g, double ds) {
  // u along the start heading, v(u) to its left; ds is arc length, so invert
  // s(u) = integral of sqrt(1 + v'(u)^2) by Newton's method (s'(u) >= 1, so it converges).
  const auto speed = [&](double u) {
    const double slope = g.poly3.SlopeAt(u);
    return std::sqrt(1.0 + slope * slope);
  };
  double u = ds;
  for (int i = 0; i < 30; ++i) {
    const double error = Integrate(speed, u, 2.0, 0.0) - ds;
    u -= error / speed(u);
    if (std::abs(error) < 1e-12) break;
  }
  return {Vector2d(g.x, g.y) + Rotate(g.hdg_rad, u, g.poly3.At(u)),
          g.hdg_rad + std::atan(g.poly3.SlopeAt(u))};
}

RefPoint ParamPoly3(const Geometry& g, double ds) {
  const double p = g.normalized ? (g.length_m > 0.0 ? ds / g.length_m : 0.0) : ds;
  const double du = g.u_poly.SlopeAt(p), dv = g.v_poly.SlopeAt(p);
  return {Vector2d(g.x, g.y) + Rotate(g.hdg_rad, g.u_poly.At(p), g.v_poly.At(p)),
          g.hdg_rad + std::atan2(dv, du)};
}

}  // namespace

RefPoint EvaluateGeometry(const Geometry& g, double ds) {
  switch (g.kind) {
    case GeometryKind::kLine:
      return {Vector2d(g.x, g.y) + ds * Vector2d(std::cos(g.hdg_rad), std::sin(g.hdg_rad)),
              g.hdg_rad};
    case GeometryKind::kArc: {
      const double k = g.curvature;
      if (std::abs(k) < 1e-12) {
        Geometry line = g;
        line.kind = GeometryKind::kLine;
        return EvaluateGeometry(line, ds);
      }
      const double h = g.hdg_rad + k * ds;
      return {Vector2d(g.x + (std::sin(h) - std::sin(g.hdg_rad)) / k,
                       g.y - (std::cos(h) - std::cos(g.hdg_rad)) / k),
              h};
    }
    case GeometryKind::kSpiral:
      return Spiral(g, ds);
    case GeometryKind::kPoly3:
      return Poly3(g, ds);
    case GeometryKind::kParamPoly3:
      return ParamPoly3(g, ds);
  }
  return {};
}

RefPoint ReferencePoint(const Road& road, double s) {
  const std::vector<Geometry>& gs = road.geometries;
  // The last record starting at or before s (records are in s order in valid maps).
  auto it = std::upper_bound(gs.begin(), gs.end(), s,
                             [](double value, const Geometry& g) { return value < g.s; });
  const Geometry& g = it == gs.begin() ? gs.front() : *(it - 1);
  // The last record may fall a little short of the road's length: extend it.
  const double ds = std::max(0.0, s - g.s);
  return EvaluateGeometry(g, &g == &gs.back() ? ds : std::min(ds, g.length_m));
}

Vector2d OffsetPoint(const RefPoint& ref, double t_m) {
  return ref.p + t_m * Vector2d(-std::sin(ref.hdg_rad), std::cos(ref.hdg_rad));
}

}  // namespace jointsim::sim::opendrive
