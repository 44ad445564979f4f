#include "agents/actor_loss.h"

#include "common/error.h"

namespace usc {

double actor_loss(Mlp& actor, MlpWork& aw, const Mlp& qr, const Mlp& qc, MlpWork& qw, const Eigen::MatrixXf& S,
                  float lambda, bool with_cost, bool grad) {
  const int B = aw.cols, O = static_cast<int>(S.rows()), M = actor.out_dim();
  if (!qr.same_shape(qc)) throw UscError("actor loss: Q_R and Q_C must share one shape (one workspace)");
  const float scale = with_cost ? 1.0f / (1.0f + lambda) : 1.0f;
  qw.input().topRows(O) = S;
  qw.input().bottomRows(M) = aw.output();
  qr.forward(qw);
  double loss = -static_cast<double>(qw.output().sum());
  if (grad) {
    qw.output_grad().setConstant(-scale / B);
    qr.backprop(qw, false);
    // Only the action rows of dL/d[s; a] are needed: W_1's action columns, not the whole input.
    aw.output_grad().noalias() = qr.W(1).rightCols(M).transpose() * qw.delta[1];
  }
  if (with_cost) {   // also at lambda = 0, so that the cost of an update does not depend on lambda
    qc.forward(qw);
    loss += lambda * static_cast<double>(qw.output().sum());
    if (grad) {
      qw.output_grad().setConstant(lambda * scale / B);
      qc.backprop(qw, false);
      aw.output_grad().noalias() += qc.W(1).rightCols(M).transpose() * qw.delta[1];
    }
  }
  if (grad) actor.backward(aw, false);
  return loss * scale / B;
}

}  // namespace usc
