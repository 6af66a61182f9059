#include "planning/bspline.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace jointsim::planning {

QuadraticBSpline::QuadraticBSpline(std::span<const Eigen::Vector2d> control_points)
    : control_(control_points.begin(), control_points.end()) {
  if (control_.empty()) return;
  const size_t count = control_.size();
  degree_ = count >= 3 ? 2 : static_cast<int>(count) - 1;
  // Cumulative chord length of the control polygon.
  std::vector<double> s(count, 0.0);
  for (size_t i = 1; i < count; ++i) s[i] = s[i - 1] + (control_[i] - control_[i - 1]).norm();
  const size_t p = static_cast<size_t>(degree_);
  knots_.assign(count + p + 1, 0.0);
  for (size_t i = 0; i <= p; ++i) knots_[knots_.size() - 1 - i] = s.back();
  // de Boor averaging of the chord-length parameters (The NURBS Book, eq. 9.8).
  for (size_t j = 1; j + p < count; ++j) {
    double sum = 0.0;
    for (size_t i = j; i < j + p; ++i) sum += s[i];
    knots_[j + p] = p > 0 ? sum / static_cast<double>(p) : s[j];
  }
}

Eigen::Vector2d QuadraticBSpline::Evaluate(double u) const {
  if (control_.empty()) return Eigen::Vector2d::Zero();
  if (degree_ == 0) return control_[0];
  const size_t p = static_cast<size_t>(degree_);
  const size_t n = control_.size() - 1;
  u = std::clamp(u, knots_.front(), knots_.back());
  // Knot span k with knots_[k] <= u < knots_[k+1], k in [p, n] (the last span takes u = end).
  const auto it = std::upper_bound(knots_.begin() + static_cast<std::ptrdiff_t>(p),
                                   knots_.begin() + static_cast<std::ptrdiff_t>(n + 1), u);
  const size_t k = static_cast<size_t>(it - knots_.begin()) - 1;
  std::array<Eigen::Vector2d, 3> d;
  for (size_t j = 0; j <= p; ++j) d[j] = control_[j + k - p];
  for (size_t r = 1; r <= p; ++r) {
    for (size_t j = p; j >= r; --j) {
      const size_t i = j + k - p;
      const double span = knots_[i + p + 1 - r] - knots_[i];
      const double alpha = span > 0.0 ? (u - knots_[i]) / span : 0.0;
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[p];
}

std::vector<double> QuadraticBSpline::DistinctKnots() const {
  std::vector<double> distinct;
  for (const double t : knots_) {
    if (distinct.empty() || t > distinct.back()) distinct.push_back(t);
  }
  return distinct;
}

std::vector<Eigen::Vector2d> ResampleByArcLength(const QuadraticBSpline& spline, double step_m,
                                                 double eval_step_m,
                                                 std::vector<double>* resampled_s_m) {
  std::vector<Eigen::Vector2d> out;
  if (resampled_s_m != nullptr) resampled_s_m->clear();
  Eigen::Vector2d previous = spline.Evaluate(0.0);
  out.reserve(static_cast<size_t>(spline.parameter_end() / step_m) + 2);
  out.push_back(previous);
  if (resampled_s_m != nullptr) resampled_s_m->push_back(0.0);
  const std::vector<double> knots = spline.DistinctKnots();
  double s = 0.0;          // arc length of the dense curve at `previous`
  double next_s = step_m;  // arc length of the next resampled point
  for (size_t span = 0; span + 1 < knots.size(); ++span) {
    const double u0 = knots[span];
    const double width = knots[span + 1] - u0;
    // Within a knot span the curve is one quadratic polynomial: as a Bezier curve b0 b1 b2,
    // found from its ends and its middle (C(mid) = (b0 + 2 b1 + b2) / 4), it is evaluated
    // densely without the knot search of Evaluate.
    const Eigen::Vector2d b0 = previous;
    const Eigen::Vector2d b2 = spline.Evaluate(knots[span + 1]);
    const Eigen::Vector2d b1 = 2.0 * spline.Evaluate(u0 + 0.5 * width) - 0.5 * (b0 + b2);
    const int pieces = std::max(2, static_cast<int>(std::ceil(width / eval_step_m)));
    for (int i = 1; i <= pieces; ++i) {
      const double t = static_cast<double>(i) / pieces;
      const Eigen::Vector2d p =
          i == pieces ? b2 : (1.0 - t) * (1.0 - t) * b0 + 2.0 * (1.0 - t) * t * b1 + t * t * b2;
      const double length = (p - previous).norm();
      // Emit every resampled point that falls on this dense chord.
      while (length > 0.0 && next_s <= s + length) {
        out.push_back(previous + (next_s - s) / length * (p - previous));
        if (resampled_s_m != nullptr) resampled_s_m->push_back(next_s);
        next_s += step_m;
      }
      s += length;
      previous = p;
    }
  }
  // The spline's end closes the path unless a resampled point already sits on it.
  if ((out.back() - previous).norm() > 1e-3) {
    out.push_back(previous);
    if (resampled_s_m != nullptr) resampled_s_m->push_back(s);
  }
  return out;
}

std::vector<Eigen::Vector2d> SmoothPath(std::span<const Eigen::Vector2d> control_points,
                                        double step_m, double eval_step_m,
                                        std::vector<double>* resampled_s_m) {
  if (control_points.empty()) {
    if (resampled_s_m != nullptr) resampled_s_m->clear();
    return {};
  }
  return ResampleByArcLength(QuadraticBSpline(control_points), step_m, eval_step_m, resampled_s_m);
}

}  // namespace jointsim::planning
