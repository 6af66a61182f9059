#include "control/pid.h"

#include <algorithm>
#include <numeric>

namespace jointsim::control {

Pid::Pid(PidGains gains, double dt_s, double output_min, double output_max)
    : gains_(gains), dt_s_(dt_s), output_min_(output_min), output_max_(output_max) {}

double Pid::Step(double error) {
  errors_[next_] = error;
  next_ = (next_ + 1) % kBufferSize;
  count_ = std::min(count_ + 1, kBufferSize);
  double derivative = 0.0;
  double integral = 0.0;
  if (count_ >= 2) {
    derivative = (error - last_error_) / dt_s_;
    // The buffer holds the last count_ errors; older slots are zero until filled.
    integral = std::accumulate(errors_.begin(), errors_.end(), 0.0) * dt_s_;
  }
  last_error_ = error;
  const double u = gains_.kp * error + gains_.kd * derivative + gains_.ki * integral;
  return std::clamp(u, output_min_, output_max_);
}

void Pid::Reset() {
  errors_.fill(0.0);
  count_ = 0;
  next_ = 0;
  last_error_ = 0.0;
}

}  // namespace jointsim::control
