#pragma once
// The guards on what the learner produces (docs/training.md "Divergence guards"): the statistics of
// every update, and a probe of the parameters (the actor and both critics on one observation) at
// each log row and before each checkpoint. The loop turns a finding into a DivergenceError that
// says when it happened; the checks themselves allocate nothing.
#include <Eigen/Core>

#include <cstdint>
#include <string>

#include "agents/agent.h"
#include "train/update_stat_fields.h"

namespace usc {

class DivergenceGuard {
 public:
  DivergenceGuard(int obs_dim, int act_dim);

  // Index of the first field of one update's statistics that is not finite although it must be,
  // else -1. An infinity always counts. NaN counts for the fields that apply to the agent: the
  // reward-critic loss, the actor loss and lambda, plus every field that was finite in the first
  // update checked (an agent without a cost critic reports NaN there from the start).
  int first_bad_stat(const UpdateStatValues& v);
  // "non-finite loss/statistic <name> (nan) in update <n>" for the field first_bad_stat found.
  static std::string bad_stat_text(int field, double value, int64_t update);

  // nullptr when the actor and both critics give finite outputs at (obs, act), else which one does
  // not ("the actor's output").
  const char* probe_parameters(Agent& agent, const Eigen::VectorXf& obs, const Eigen::VectorXf& act);

  // The fields that apply (bit i = field i; -1 = not known before the first update). Saved in
  // checkpoints so a resumed run judges NaN the same way.
  int applicable() const { return applicable_; }
  void set_applicable(int mask) { applicable_ = mask; }

 private:
  int applicable_ = -1;
  Eigen::MatrixXf probe_obs_, probe_act_;
  Eigen::VectorXf probe_out_;
};

}  // namespace usc
