#pragma once
// Deterministic actor loss through the critics' input gradients:
//   L = mean_B[ -Q_R(s, pi(s)) + lambda Q_C(s, pi(s)) ] / (1 + lambda)   (with_cost; OmniSafe DDPGLag)
//   L = mean_B[ -Q_R(s, pi(s)) ]                                          (ddpg)
// `aw` holds pi's forward pass on S (the caller runs actor.forward), `qw` is a critic workspace of the
// same width. With grad, adds dL/dpsi to actor.grads() (critic gradients are not touched).
#include <Eigen/Core>

#include "agents/nn/mlp.h"

namespace usc {

double actor_loss(Mlp& actor, MlpWork& aw, const Mlp& qr, const Mlp& qc, MlpWork& qw, const Eigen::MatrixXf& S,
                  float lambda, bool with_cost, bool grad);

}  // namespace usc
