#include "perception/imm.h"

#include <cmath>

#include "core/pose2.h"

namespace jointsim::perception {

ModeMatrix ModeTransitionConfig::Matrix() const {
  ModeMatrix p;
  p << 1.0 - cv_to_ctrv - cv_to_ca, cv_to_ctrv, cv_to_ca,     //
      ctrv_to_cv, 1.0 - ctrv_to_cv - ctrv_to_ca, ctrv_to_ca,  //
      ca_to_cv, ca_to_ctrv, 1.0 - ca_to_cv - ca_to_ctrv;
  return p;
}

ImmMixing MixingProbabilities(const ModeMatrix& transition, const ModeVector& probability) {
  ImmMixing mixing;
  mixing.predicted = transition.transpose() * probability;  // eq. 11.6.6-8
  for (int j = 0; j < kMotionModelCount; ++j) {
    for (int i = 0; i < kMotionModelCount; ++i) {  // eq. 11.6.6-7
      mixing.weights(i, j) = mixing.predicted(j) > 0.0
                                 ? transition(i, j) * probability(i) / mixing.predicted(j)
                                 : (i == j ? 1.0 : 0.0);
    }
  }
  return mixing;
}

GaussianState MergeGaussians(const std::array<GaussianState, kMotionModelCount>& states,
                             const ModeVector& weights) {
  // Yaw is an angle: each model's as its offset from the first's (they differ by little).
  const double yaw_reference = states[0].x(kYaw);
  std::array<MotionState, kMotionModelCount> x;
  GaussianState merged;
  merged.x.setZero();
  for (int i = 0; i < kMotionModelCount; ++i) {
    x[i] = states[i].x;
    x[i](kYaw) = yaw_reference + core::WrapAngle(x[i](kYaw) - yaw_reference);
    merged.x += weights(i) * x[i];
  }
  merged.P.setZero();
  for (int i = 0; i < kMotionModelCount; ++i) {
    const MotionState d = x[i] - merged.x;
    merged.P += weights(i) * (states[i].P + d * d.transpose());
  }
  merged.x(kYaw) = core::WrapAngle(merged.x(kYaw));
  merged.P = 0.5 * (merged.P + merged.P.transpose());
  return merged;
}

std::array<GaussianState, kMotionModelCount> MixStates(
    const std::array<GaussianState, kMotionModelCount>& states, const ImmMixing& mixing) {
  std::array<GaussianState, kMotionModelCount> mixed;
  for (int j = 0; j < kMotionModelCount; ++j) {
    mixed[j] = MergeGaussians(states, mixing.weights.col(j));
  }
  return mixed;
}

ModeVector UpdateModeProbabilities(const ModeVector& predicted, const ModeVector& log_likelihood) {
  const double top = log_likelihood.maxCoeff();
  ModeVector mu;
  for (int j = 0; j < kMotionModelCount; ++j) {
    mu(j) = predicted(j) * std::exp(log_likelihood(j) - top);
  }
  const double sum = mu.sum();
  return sum > 0.0 ? ModeVector(mu / sum) : predicted;
}

void ImmInitialise(const GaussianState& state, ImmFilter& filter) {
  for (GaussianState& model : filter.models) model = state;
  filter.probability = ModeVector::Constant(1.0 / kMotionModelCount);
  filter.combined = state;
}

void ImmPredict(const ImmConfig& config, double dt_s, ImmFilter& filter) {
  const ImmMixing mixing = MixingProbabilities(config.transition.Matrix(), filter.probability);
  filter.models = MixStates(filter.models, mixing);
  for (int j = 0; j < kMotionModelCount; ++j) {
    EkfPredict(kMotionModels[j], config.noise, dt_s, filter.models[j]);
  }
  filter.probability = mixing.predicted;
  filter.combined = MergeGaussians(filter.models, filter.probability);
}

void ImmUpdatePose(const PoseMeasurement& z, ImmFilter& filter) {
  ModeVector log_likelihood;
  for (int j = 0; j < kMotionModelCount; ++j) {
    log_likelihood(j) = KalmanUpdatePose(z, filter.models[j]).LogLikelihood();
  }
  filter.probability = UpdateModeProbabilities(filter.probability, log_likelihood);
  filter.combined = MergeGaussians(filter.models, filter.probability);
}

void ImmUpdateSpeed(double speed_mps, double std_mps, ImmFilter& filter) {
  ModeVector log_likelihood;
  for (int j = 0; j < kMotionModelCount; ++j) {
    log_likelihood(j) = KalmanUpdateSpeed(speed_mps, std_mps, filter.models[j]);
  }
  filter.probability = UpdateModeProbabilities(filter.probability, log_likelihood);
  filter.combined = MergeGaussians(filter.models, filter.probability);
}

void ImmFlipHeading(ImmFilter& filter) {
  for (GaussianState& model : filter.models) FlipHeading(model);
  FlipHeading(filter.combined);
}

}  // namespace jointsim::perception
