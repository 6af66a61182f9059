#pragma once
// Interacting multiple model (IMM) estimator over the CV, CTRV and CA models of motion_models.h
// (Blom and Bar-Shalom 1988; the steps as in Bar-Shalom, Li and Kirubarajan 2001, sec. 11.6.6):
//   1. mixing probabilities mu_{i|j} = p_ij mu_i / c_j, c_j = sum_i p_ij mu_i   (11.6.6-7, -8)
//   2. mixed initial condition of each model j: moment-matched mixture           (11.6.6-9, -10)
//   3. each model's EKF prediction and update                                   (11.6.6-11)
//   4. mode probabilities mu_j = Lambda_j c_j / sum_k Lambda_k c_k               (11.6.6-15)
//   5. combined estimate for output: the moment-matched mixture by mu            (11.6.6-16, -17)
// Each step is a small function; ImmPredict and ImmUpdatePose chain them.

#include <Eigen/Core>
#include <array>

#include "perception/motion_models.h"

namespace jointsim::perception {

using ModeVector = Eigen::Vector3d;  ///< one entry per MotionModel, in kMotionModels order
using ModeMatrix = Eigen::Matrix3d;

/// Markov model switching, per 20 Hz frame: p_ij = P(model j now | model i one frame ago). The
/// switching probabilities (i != j) are set; the diagonal is what remains of each row (the sum
/// of a row's switching probabilities must be at most 1). 0.01 each keeps a model for 50 frames
/// (2.5 s) on average: a turn or a braking manoeuvre lasts a few seconds, and a parked car's
/// speed stays below 0.1 m/s only when little of the CA and CTRV models' wandering speed is
/// mixed into it (0.02 each: 0.09 m/s). CV to CA is 0.02: a car pulling away from rest is in
/// CA sooner (the CI scenario's seed 9: Dyn. R=20 E_v 0.173 -> 0.146 m/s with the outline's
/// speed), and a parked car seen by its boxes alone stays below 0.1 m/s (Imm.ParkedCarStaysParked:
/// 0.080; 0.105 at 0.03). CA to CV is 0.003: CA is kept for 77 frames (3.8 s) on average, the
/// time a town car takes to pull away to its cruising speed, so a vehicle still accelerating
/// is not mixed back into CV half way (seed 9's truck pulling away beside the ego: Dyn. R=15
/// E_v 0.154 -> 0.142 m/s).
struct ModeTransitionConfig {
  double cv_to_ctrv = 0.01;
  double cv_to_ca = 0.02;
  double ctrv_to_cv = 0.01;
  double ctrv_to_ca = 0.01;
  double ca_to_cv = 0.003;
  double ca_to_ctrv = 0.01;

  ModeMatrix Matrix() const;
};

struct ImmConfig {
  MotionNoiseConfig noise;
  ModeTransitionConfig transition;
};

struct ImmFilter {
  std::array<GaussianState, kMotionModelCount> models;
  ModeVector probability = ModeVector::Constant(1.0 / kMotionModelCount);
  GaussianState combined;  ///< step 5, refreshed by every function below that changes the filter
};

/// Step 1. predicted(j) = c_j; weights(i, j) = mu_{i|j} (each column sums to 1).
struct ImmMixing {
  ModeVector predicted = ModeVector::Zero();
  ModeMatrix weights = ModeMatrix::Zero();
};
ImmMixing MixingProbabilities(const ModeMatrix& transition, const ModeVector& probability);

/// Moment matching of a mixture of the models' Gaussians (steps 2 and 5): mean sum w_i x_i
/// (yaw averaged as offsets from the first model's), covariance sum w_i (P_i + d_i d_i^T).
GaussianState MergeGaussians(const std::array<GaussianState, kMotionModelCount>& states,
                             const ModeVector& weights);

/// Step 2 for every model j: MergeGaussians with the column mixing.weights(:, j).
std::array<GaussianState, kMotionModelCount> MixStates(
    const std::array<GaussianState, kMotionModelCount>& states, const ImmMixing& mixing);

/// Step 4 from the predicted mode probabilities and each model's log-likelihood (normalised in
/// the log domain: a far-off measurement does not underflow every model to 0).
ModeVector UpdateModeProbabilities(const ModeVector& predicted, const ModeVector& log_likelihood);

/// Every model starts at the same Gaussian; the mode probabilities are uniform.
void ImmInitialise(const GaussianState& state, ImmFilter& filter);

/// Steps 1-3 (prediction) and 5: after it, filter.probability holds the predicted c_j.
void ImmPredict(const ImmConfig& config, double dt_s, ImmFilter& filter);

/// Steps 3 (update), 4 and 5 with a pose measurement.
void ImmUpdatePose(const PoseMeasurement& z, ImmFilter& filter);

/// Steps 3 (update), 4 and 5 with a measured speed along the heading (KalmanUpdateSpeed).
void ImmUpdateSpeed(double speed_mps, double std_mps, ImmFilter& filter);

/// FlipHeading of every model (and of the combination).
void ImmFlipHeading(ImmFilter& filter);

}  // namespace jointsim::perception
