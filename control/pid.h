#pragma once
// A discrete PID in the form CARLA's local planner uses: the integral and derivative come from
// a short buffer of recent errors (integral = sum of the buffered errors x dt), output clipped.

#include <array>
#include <cstddef>

namespace jointsim::control {

struct PidGains {
  double kp = 1.0;
  double ki = 0.0;
  double kd = 0.0;
};

class Pid {
 public:
  static constexpr size_t kBufferSize = 10;  ///< CARLA's deque(maxlen=10)

  Pid(PidGains gains, double dt_s, double output_min, double output_max);

  /// One step: the error this tick; returns the clipped output.
  double Step(double error);
  void Reset();

 private:
  PidGains gains_;
  double dt_s_;
  double output_min_;
  double output_max_;
  std::array<double, kBufferSize> errors_{};
  size_t count_ = 0;  ///< errors seen, saturating at the buffer size
  size_t next_ = 0;   ///< ring position of the next error
  double last_error_ = 0.0;
};

}  // namespace jointsim::control
