// usc_testbed._core.VectorEnv: testbed/core/vector_env.h from Python. Batches are numpy arrays with
// one env per row (num_envs x dim); an Eigen column-major dim x num_envs matrix has exactly that
// memory layout, so actions go in and observations come out with one copy and no reordering.
// The GIL is released while the envs step, so other Python threads run meanwhile.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arrays.h"
#include "env_maker.h"
#include "seeds.h"
#include "usc/envs.h"

namespace usc::py {
namespace {

AutoReset parse_autoreset(const std::string& s) {
  if (s == "same_step") return AutoReset::SameStep;
  if (s == "next_step") return AutoReset::NextStep;
  if (s == "disabled") return AutoReset::Disabled;
  throw pyb::value_error("VectorEnv: autoreset must be 'same_step', 'next_step' or 'disabled', got '" + s + "'");
}

pyb::array_t<bool> bool_array(const uint8_t* v, pyb::ssize_t n) {
  pyb::array_t<bool> out(n);
  bool* o = out.mutable_data();
  for (pyb::ssize_t i = 0; i < n; ++i) o[i] = v[i] != 0;
  return out;
}

class PyVectorEnv {
 public:
  PyVectorEnv(const std::string& id, int num_envs, const pyb::object& seed, const std::string& autoreset,
              int num_threads, const pyb::dict& overrides)
      : mode_(parse_autoreset(autoreset)), first_seed_(parse_seed(seed, "VectorEnv")) {
    if (num_envs < 1) throw pyb::value_error("VectorEnv: num_envs must be >= 1, got " + std::to_string(num_envs));
    if (num_threads < 0) throw pyb::value_error("VectorEnv: num_threads must be >= 0 (0 = one per core), got " + std::to_string(num_threads));
    vec_ = std::make_unique<VectorEnv>(num_envs, env_factory(id, overrides), num_threads, mode_);
    for (int i = 0; i < num_envs; ++i) cars_.push_back(vec_->env(i).car_env());
    actions_.setZero(vec_->spec().action_space.size(), num_envs);
    ended_.assign(num_envs, 0);
  }

  int num_envs() const { return vec_->num_envs(); }
  int num_threads() const { return vec_->num_threads(); }
  std::string autoreset() const {
    return mode_ == AutoReset::SameStep ? "same_step" : mode_ == AutoReset::NextStep ? "next_step" : "disabled";
  }
  bool closed() const { return closed_; }
  void close() { closed_ = true; }
  const EnvSpec& spec() const { return vec_->spec(); }

  pyb::tuple reset(const pyb::object& seed, const pyb::object& options) {
    require_open("reset()");
    std::optional<uint64_t> sd = parse_seed(seed, "VectorEnv.reset()");
    if (!sd && !ever_reset_) sd = first_seed_;  // the constructor's seed seeds the first reset
    const pyb::dict opt = parse_options(options, "VectorEnv.reset()", "reset_mask");
    if (opt.contains("reset_mask")) {
      if (!ever_reset_) throw std::runtime_error("VectorEnv.reset(): the first reset resets every env (no reset_mask)");
      const F64Array mask = real_array(opt["reset_mask"], "VectorEnv.reset(): reset_mask");
      if (mask.ndim() != 1 || mask.shape(0) != num_envs())
        throw pyb::value_error("VectorEnv.reset(): reset_mask must have shape (" + std::to_string(num_envs()) + ",), got " +
                               shape_text(mask));
      for (int i = 0; i < num_envs(); ++i) {
        if (mask.data()[i] == 0.0) continue;
        vec_->reset_env(i, sd ? std::optional<uint64_t>(*sd + i) : std::nullopt);
        ended_[i] = 0;
      }
    } else {
      {
        Busy busy(busy_);
        pyb::gil_scoped_release free;
        vec_->reset(sd);
      }
      std::fill(ended_.begin(), ended_.end(), 0);
    }
    ever_reset_ = true;
    return pyb::make_tuple(observations(vec_->observations()), infos(vec_->reset_infos(), true));
  }

  pyb::tuple step(pyb::handle actions) {
    require_open("step()");
    if (!ever_reset_) throw std::runtime_error("VectorEnv.step(): needs reset() before the first step");
    const int n = num_envs(), m = static_cast<int>(actions_.rows());
    const F64Array a = real_array(actions, "VectorEnv.step(): actions");
    if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != m)
      throw pyb::value_error("VectorEnv.step(): actions must have shape (" + std::to_string(n) + ", " + std::to_string(m) +
                             "), got " + shape_text(a));
    require_finite(a.data(), a.size(), "VectorEnv.step(): actions");
    if (mode_ == AutoReset::Disabled) {
      std::string which;
      for (int i = 0; i < n; ++i) if (ended_[i]) which += (which.empty() ? "" : ", ") + std::to_string(i);
      if (!which.empty())
        throw std::runtime_error("VectorEnv.step(): autoreset is disabled and the episode of env(s) " + which +
                                 " has ended; reset them with reset(options={'reset_mask': mask})");
    }
    std::memcpy(actions_.data(), a.data(), sizeof(double) * static_cast<size_t>(n) * m);
    {
      Busy busy(busy_);
      pyb::gil_scoped_release free;
      vec_->step(actions_);
    }
    const auto& term = vec_->terminated();
    const auto& trunc = vec_->truncated();
    pyb::dict info = infos(vec_->infos(), true);
    bool any_end = false;
    for (int i = 0; i < n; ++i) {
      ended_[i] = term[i] || trunc[i];
      any_end = any_end || ended_[i];
    }
    if (mode_ == AutoReset::SameStep && any_end) {
      // Safety-Gymnasium / Gymnasium same-step autoreset: the finished episodes' last observation
      // and info next to the new episodes' first observation.
      pyb::object final_obs = pyb::module_::import("numpy").attr("empty")(n, pyb::arg("dtype") = "O");
      pyb::array_t<bool> mask = bool_array(ended_.data(), n);
      const Eigen::MatrixXd& fo = vec_->final_observations();
      for (int i = 0; i < n; ++i)
        final_obs.attr("__setitem__")(i, ended_[i] ? pyb::object(copy_vector(fo.col(i).data(), fo.rows())) : pyb::none());
      info["final_obs"] = final_obs;
      info["_final_obs"] = mask;
      info["final_info"] = infos(vec_->infos(), false);
      info["_final_info"] = mask;
    }
    return pyb::make_tuple(observations(vec_->observations()), copy_vector(vec_->rewards().data(), n),
                           copy_vector(vec_->costs().data(), n), bool_array(term.data(), n), bool_array(trunc.data(), n),
                           info);
  }

 private:
  void require_open(const char* what) const {
    if (closed_) throw std::runtime_error(std::string("VectorEnv.") + what + ": the vector env " + spec().id + " is closed");
    if (busy_)
      throw std::runtime_error(std::string("VectorEnv.") + what + ": the vector env " + spec().id +
                               " is being stepped by another thread (use one vector env per thread)");
  }

  // Set (under the GIL) while the envs run with the GIL released; see require_open.
  struct Busy {
    explicit Busy(bool& b) : flag(b) { flag = true; }
    ~Busy() { flag = false; }
    bool& flag;
  };

  pyb::array_t<double> observations(const Eigen::MatrixXd& obs) const {
    return copy_rows(obs.data(), obs.cols(), obs.rows());
  }

  // Gymnasium's vector info: each key one array over the envs; the episode figures only where an
  // episode ended (mask "_episode"). `with_pose`: the car pose now (after any autoreset).
  pyb::dict infos(const std::vector<Info>& in, bool with_pose) const {
    const int n = num_envs();
    std::vector<const char*> names;
    for (const Info& f : in)
      for (int k = 0; k < f.n_parts; ++k) {
        bool seen = false;
        for (const char* s : names) seen = seen || std::strcmp(s, f.part_names[k]) == 0;
        if (!seen) names.push_back(f.part_names[k]);
      }
    pyb::dict d;
    for (const char* name : names) {
      pyb::array_t<double> v(n);
      double* p = v.mutable_data();
      for (int i = 0; i < n; ++i) p[i] = in[i].part(name).value_or(0.0);
      d[name] = v;
    }
    pyb::array_t<double> cost_sum(n);
    pyb::array_t<bool> goal_met(n);
    bool any_done = false;
    for (int i = 0; i < n; ++i) {
      cost_sum.mutable_data()[i] = in[i].cost_sum;
      goal_met.mutable_data()[i] = in[i].goal_met;
      any_done = any_done || in[i].episode_done;
    }
    d["cost_sum"] = cost_sum;
    d["goal_met"] = goal_met;
    if (cars_[0]) {
      if (with_pose) {
        pyb::array_t<double> pose({n, 3});
        double* p = pose.mutable_data();
        for (int i = 0; i < n; ++i) {
          const Pose2 q = cars_[i]->car_pose();
          p[3 * i] = q.x; p[3 * i + 1] = q.y; p[3 * i + 2] = q.yaw;
        }
        d["car_pose"] = pose;
      }
    } else {
      pyb::array_t<double> success(n);
      pyb::array_t<bool> exception(n);
      for (int i = 0; i < n; ++i) {
        success.mutable_data()[i] = in[i].is_success;
        exception.mutable_data()[i] = in[i].cost_exception;
      }
      d["is_success"] = success;
      d["cost_exception"] = exception;
    }
    if (any_done) {
      pyb::array_t<double> ret(n), cost(n);
      pyb::array_t<int64_t> len(n);
      pyb::array_t<bool> mask(n);
      for (int i = 0; i < n; ++i) {
        const bool e = in[i].episode_done;
        ret.mutable_data()[i] = e ? in[i].episode_return : 0.0;
        cost.mutable_data()[i] = e ? in[i].episode_cost : 0.0;
        len.mutable_data()[i] = e ? in[i].episode_length : 0;
        mask.mutable_data()[i] = e;
      }
      d["episode_return"] = ret;
      d["episode_cost"] = cost;
      d["episode_length"] = len;
      d["_episode"] = mask;
    }
    return d;
  }

  AutoReset mode_;
  std::optional<uint64_t> first_seed_;
  std::unique_ptr<VectorEnv> vec_;
  std::vector<const CarEnv*> cars_;
  Eigen::MatrixXd actions_;        // act_dim x num_envs, copied before the GIL is released
  std::vector<uint8_t> ended_;     // the last step ended env i's episode
  bool closed_ = false;
  bool ever_reset_ = false;
  bool busy_ = false;
};

}  // namespace

void bind_vector_env(pyb::module_& m) {
  using namespace pybind11::literals;
  pyb::class_<PyVectorEnv>(m, "VectorEnv", "num_envs envs stepped in parallel in C++ threads (batches: num_envs x dim)")
      .def(pyb::init<const std::string&, int, const pyb::object&, const std::string&, int, const pyb::dict&>(), "id"_a,
           "num_envs"_a, "seed"_a = 0, "autoreset"_a = "same_step", "num_threads"_a = 0, "overrides"_a = pyb::dict())
      .def("reset", &PyVectorEnv::reset, "seed"_a = pyb::none(), "options"_a = pyb::none(),
           "reset(seed=None, options=None) -> (obs, infos); env i gets seed + i")
      .def("step", &PyVectorEnv::step, "actions"_a,
           "step(actions) -> (obs, rewards, costs, terminated, truncated, infos)")
      .def("close", &PyVectorEnv::close)
      .def_property_readonly("closed", &PyVectorEnv::closed)
      .def_property_readonly("num_envs", &PyVectorEnv::num_envs)
      .def_property_readonly("num_threads", &PyVectorEnv::num_threads)
      .def_property_readonly("autoreset", &PyVectorEnv::autoreset)
      .def_property_readonly("_id", [](const PyVectorEnv& v) { return v.spec().id; });
}

}  // namespace usc::py
