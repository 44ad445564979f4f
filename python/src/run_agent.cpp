// usc_testbed._core.RunAgent: a trained run's agent (train/run_setup.h load_run_agent: RUN/agent.bin,
// else the newest good checkpoint) for load_policy and load_cost_critic. Batches come in as numpy
// (N, dim) float arrays and go to the agent as float32 dim x N column-major matrices: the same memory
// order, so one conversion per call.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <memory>
#include <string>

#include "usc/agents.h"
#include "arrays.h"
#include "usc/training.h"

namespace usc::py {
namespace {

class RunAgent {
 public:
  explicit RunAgent(const std::string& run_dir) : rc_(load_run_config(run_dir)) {
    agent_ = load_run_agent(run_dir, rc_, &file_);
  }

  const std::string& env_id() const { return rc_.env_id; }
  const std::string& agent_name() const { return rc_.agent_name; }
  const std::string& agent_file() const { return file_; }
  int obs_dim() const { return agent_->obs_dim(); }
  int act_dim() const { return agent_->act_dim(); }
  double cost_limit() const { return rc_.agent.cost_limit; }

  // (N, obs_dim) -> (N, act_dim); a single (obs_dim,) observation -> (act_dim,).
  pyb::array_t<double> policy(pyb::handle obs) {
    bool single = false;
    const Eigen::MatrixXf o = batch(obs, obs_dim(), "policy: obs", single);
    Eigen::MatrixXf a(act_dim(), o.cols());
    agent_->policy_actions(o, a);
    return out(a, single);
  }

  // (N, obs_dim), (N, act_dim) -> (N,); single samples -> (1,) (the Python wrapper returns a float).
  pyb::array_t<double> cost_values(pyb::handle obs, pyb::handle act) { return values(obs, act, true); }
  pyb::array_t<double> reward_values(pyb::handle obs, pyb::handle act) { return values(obs, act, false); }

 private:
  pyb::array_t<double> values(pyb::handle obs, pyb::handle act, bool cost) {
    bool so = false, sa = false;
    const Eigen::MatrixXf o = batch(obs, obs_dim(), "critic: obs", so);
    const Eigen::MatrixXf a = batch(act, act_dim(), "critic: act", sa);
    if (o.cols() != a.cols())
      throw pyb::value_error("critic: obs and act must hold the same number of samples, got " + std::to_string(o.cols()) +
                             " and " + std::to_string(a.cols()));
    Eigen::VectorXf q(o.cols());
    if (cost) agent_->cost_values(o, a, q);
    else agent_->reward_values(o, a, q);
    const Eigen::VectorXd qd = q.cast<double>();
    return copy_vector(qd.data(), qd.size());
  }

  static Eigen::MatrixXf batch(pyb::handle x, int dim, const std::string& what, bool& single) {
    const F64Array a = real_array(x, what);
    single = a.ndim() == 1;
    if (!(a.ndim() == 2 && a.shape(1) == dim) && !(single && a.shape(0) == dim))
      throw pyb::value_error(what + " must have shape (N, " + std::to_string(dim) + ") or (" + std::to_string(dim) +
                             ",), got " + shape_text(a));
    require_finite(a.data(), a.size(), what);
    const pyb::ssize_t n = single ? 1 : a.shape(0);
    return Eigen::Map<const Eigen::MatrixXd>(a.data(), dim, n).cast<float>();
  }

  static pyb::array_t<double> out(const Eigen::MatrixXf& m, bool single) {
    const Eigen::MatrixXd d = m.cast<double>();
    if (single) return copy_vector(d.data(), d.rows());
    return copy_rows(d.data(), d.cols(), d.rows());
  }

  RunConfig rc_;
  std::unique_ptr<Agent> agent_;
  std::string file_;
};

}  // namespace

void bind_run_agent(pyb::module_& m) {
  using namespace pybind11::literals;
  pyb::class_<RunAgent>(m, "RunAgent", "A trained run's agent (RUN/agent.bin or the newest good checkpoint)")
      .def(pyb::init<const std::string&>(), "run_dir"_a)
      .def_property_readonly("env_id", &RunAgent::env_id)
      .def_property_readonly("agent_name", &RunAgent::agent_name)
      .def_property_readonly("agent_file", &RunAgent::agent_file)
      .def_property_readonly("obs_dim", &RunAgent::obs_dim)
      .def_property_readonly("act_dim", &RunAgent::act_dim)
      .def_property_readonly("cost_limit", &RunAgent::cost_limit)
      .def("policy", &RunAgent::policy, "obs"_a)
      .def("cost_values", &RunAgent::cost_values, "obs"_a, "act"_a)
      .def("reward_values", &RunAgent::reward_values, "obs"_a, "act"_a);
}

}  // namespace usc::py
