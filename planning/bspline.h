#pragma once
// The smooth path: a quadratic B-spline of x(s) and y(s) with the ego-frame waypoints as
// control points, resampled at a fixed arc-length step t_s (eq. 13).

#include <Eigen/Core>
#include <span>
#include <vector>

namespace jointsim::planning {

/// A clamped quadratic B-spline. Knots come from the cumulative chord length s_i of the control
/// polygon ("the reference axis is the travel euclidean distance") by de Boor's averaging,
/// t_{j+2} = (s_j + s_{j+1}) / 2, with triple end knots: for evenly spaced waypoints the knot
/// vector is open-uniform, and the curve starts and ends exactly on the first and last points.
class QuadraticBSpline {
 public:
  /// Two control points give a straight segment (degree 1); one gives a point.
  explicit QuadraticBSpline(std::span<const Eigen::Vector2d> control_points);

  /// The parameter runs over [0, parameter_end()] (metres of the control polygon).
  double parameter_end() const { return knots_.empty() ? 0.0 : knots_.back(); }
  /// C(u) by de Boor's algorithm; u is clamped to the parameter range.
  Eigen::Vector2d Evaluate(double u) const;
  /// Knot span boundaries u_0 < u_1 < ... (distinct knots), to evaluate span by span.
  std::vector<double> DistinctKnots() const;
  int degree() const { return degree_; }

 private:
  std::vector<Eigen::Vector2d> control_;
  std::vector<double> knots_;
  int degree_ = 2;
};

/// Eq. 13: points every step_m of arc length along the spline, from its start; the last point is
/// the spline's end (closer than step_m to its predecessor). The spline is evaluated densely
/// (eval_step_m of parameter) and the resampled points are interpolated along that dense curve
/// by arc length, so consecutive points are step_m apart to within a few millimetres.
/// resampled_s_m (optional) receives each point's arc length.
std::vector<Eigen::Vector2d> ResampleByArcLength(const QuadraticBSpline& spline, double step_m,
                                                 double eval_step_m,
                                                 std::vector<double>* resampled_s_m = nullptr);

/// Spline through the control points, resampled every step_m (eq. 13).
std::vector<Eigen::Vector2d> SmoothPath(std::span<const Eigen::Vector2d> control_points,
                                        double step_m, double eval_step_m,
                                        std::vector<double>* resampled_s_m = nullptr);

}  // namespace jointsim::planning
