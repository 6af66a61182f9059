#include "control/pid.h"

#include <gtest/gtest.h>

namespace jointsim::control {
namespace {

TEST(Pid, ProportionalOnlyOnTheFirstStep) {
  Pid pid({2.0, 1.0, 1.0}, 0.05, -100.0, 100.0);
  // One error in the buffer: CARLA uses neither the derivative nor the integral yet.
  EXPECT_DOUBLE_EQ(pid.Step(3.0), 6.0);
}

TEST(Pid, IntegralSumsTheLastTenErrors) {
  Pid pid({0.0, 1.0, 0.0}, 0.05, -100.0, 100.0);
  double u = 0.0;
  for (int i = 0; i < 15; ++i) u = pid.Step(2.0);
  EXPECT_NEAR(u, 10 * 2.0 * 0.05, 1e-12);  // the buffer holds ten errors, not fifteen
}

TEST(Pid, DerivativeOfTheLastTwoErrors) {
  Pid pid({0.0, 0.0, 0.5}, 0.05, -100.0, 100.0);
  pid.Step(1.0);
  EXPECT_NEAR(pid.Step(1.2), 0.5 * 0.2 / 0.05, 1e-12);
}

TEST(Pid, OutputIsClipped) {
  Pid pid({10.0, 0.0, 0.0}, 0.05, -1.0, 1.0);
  EXPECT_DOUBLE_EQ(pid.Step(5.0), 1.0);
  EXPECT_DOUBLE_EQ(pid.Step(-5.0), -1.0);
}

}  // namespace
}  // namespace jointsim::control
