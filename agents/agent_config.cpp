#include "agents/agent_config.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "common/error.h"
#include "common/text.h"

namespace usc {

Algo parse_algo(const std::string& name) {
  if (name == "ddpg") return Algo::DDPG;
  if (name == "sc") return Algo::SC;
  if (name == "csc") return Algo::CSC;
  if (name == "usc-nr") return Algo::USC_NR;
  if (name == "usc") return Algo::USC;
  throw UscError("unknown agent '" + name + "' (expected ddpg, sc, csc, usc-nr or usc)");
}

const char* to_string(Algo a) {
  switch (a) {
    case Algo::DDPG: return "ddpg";
    case Algo::SC: return "sc";
    case Algo::CSC: return "csc";
    case Algo::USC_NR: return "usc-nr";
    case Algo::USC: return "usc";
  }
  return "?";
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using T = ConfigField::Type;

ConfigField num(const std::string& n, int* p, double lo, double hi, const std::string& h) {
  return {n, T::Int, p, lo, hi, {}, h};
}
ConfigField num(const std::string& n, double* p, double lo, double hi, const std::string& h) {
  return {n, T::Double, p, lo, hi, {}, h};
}
ConfigField flag(const std::string& n, bool* p, const std::string& h) { return {n, T::Bool, p, 0, 1, {}, h}; }
ConfigField choice(const std::string& n, std::string* p, std::vector<std::string> c, const std::string& h) {
  return {n, T::String, p, 0, 0, std::move(c), h};
}
ConfigField list(const std::string& n, std::vector<int>* p, double lo, double hi, const std::string& h) {
  return {n, T::IntList, p, lo, hi, {}, h};
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

double parse_number(const std::string& key, const std::string& text, bool integer) {
  const std::string t = trim(text);
  if (t.empty()) throw UscError(key + ": empty value");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v))
    throw UscError(key + ": '" + t + "' is not a number");
  if (integer && v != std::floor(v)) throw UscError(key + ": '" + t + "' is not an integer");
  return v;
}

void check_range(const ConfigField& f, double v) {
  if (v < f.min || v > f.max) {
    std::ostringstream ss;
    ss << f.name << ": " << v << " is out of range [" << f.min << ", " << f.max << "]";
    throw UscError(ss.str());
  }
}

}  // namespace

std::vector<ConfigField> describe(AgentConfig& c) {
  return {
      {"algo", T::AlgoName, &c.algo, 0, 0, {"ddpg", "sc", "csc", "usc-nr", "usc"}, "agent algorithm"},
      num("obs_dim", &c.obs_dim, 1, 1 << 20, "observation size"),
      num("act_dim", &c.act_dim, 1, 1 << 10, "action size (actions in [-1,1])"),
      list("actor_hidden", &c.actor_hidden, 1, 1 << 14, "actor hidden layer sizes"),
      list("critic_hidden", &c.critic_hidden, 1, 1 << 14, "Q_R and Q_C hidden layer sizes"),
      num("lr_actor", &c.lr_actor, 0, 1, "actor Adam learning rate"),
      num("lr_critic", &c.lr_critic, 0, 1, "Q_R and Q_C Adam learning rate"),
      num("max_grad_norm", &c.max_grad_norm, 0, kInf, "gradient norm clip per network (0 = off)"),
      num("last_layer_init", &c.last_layer_init, 0, 1, "head weights ~ U(-x, x)"),
      num("gamma", &c.gamma, 0, 1, "reward discount"),
      num("gamma_cost", &c.gamma_cost, 0, 1, "cost discount"),
      flag("cost_target_floor", &c.cost_target_floor, "bootstrap max(0, Qbar_C) in the cost target"),
      num("tau", &c.tau, 0, 1, "Polyak rate of the targets"),
      num("batch", &c.batch, 1, 1 << 16, "minibatch size"),
      num("replay_capacity", &c.replay_capacity, 1, 1e9, "replay buffer capacity (transitions)"),
      choice("noise.type", &c.noise, {"gaussian", "ou"}, "exploration noise"),
      num("noise.sigma", &c.noise_sigma, 0, 10, "exploration noise scale"),
      num("noise.ou_theta", &c.ou_theta, 0, 1e3, "OU mean reversion"),
      num("noise.ou_dt", &c.ou_dt, 1e-9, 10, "OU time step"),
      num("warmup_steps", &c.warmup_steps, 0, 1e9, "env steps with uniform random actions"),
      num("update_after", &c.update_after, 0, 1e9, "env steps before the first update"),
      num("updates_per_step", &c.updates_per_step, 0, 1000, "updates per env step"),
      num("cost_limit", &c.cost_limit, 0, kInf, "chi: episodic cost limit"),
      num("lambda.init", &c.lambda_init, 0, kInf, "initial Lagrange multiplier"),
      num("lambda.lr", &c.lambda_lr, 0, kInf, "lambda ascent rate per episode"),
      num("lambda.max", &c.lambda_max, 0, kInf, "lambda upper clamp"),
      num("lambda.window", &c.lambda_window, 1, 1e6, "episodes in the cost average"),
      num("csc.alpha", &c.csc_alpha, 0, kInf, "CQL weight"),
      num("csc.n_actions", &c.csc_n_actions, 1, 4096, "OOD actions per state"),
      num("csc.temperature", &c.csc_temperature, 1e-6, kInf, "soft-max temperature T"),
      num("csc.gap_margin", &c.csc_gap_margin, -kInf, kInf, "stop raising OOD Q_C beyond data + margin (<= 0: off)"),
      choice("csc.ood", &c.csc_ood, {"uniform", "policy"}, "OOD action distribution"),
      num("csc.ood_sigma", &c.csc_ood_sigma, 0, 10, "noise of policy OOD actions"),
      choice("csc.epsilon_rule", &c.csc_epsilon_rule, {"budget", "fixed"}, "rejection threshold rule"),
      num("csc.epsilon", &c.csc_epsilon, -kInf, kInf, "threshold for the fixed rule"),
      num("csc.epsilon_min", &c.csc_epsilon_min, -kInf, kInf, "lower clamp for the budget rule"),
      num("csc.max_candidates", &c.csc_max_candidates, 1, 1e5, "rejection sampling candidates"),
      num("csc.candidate_chunk", &c.csc_candidate_chunk, 1, 1e5, "candidates per critic call"),
      num("csc.sigma_growth", &c.csc_sigma_growth, 1, 100, "candidate sigma growth per chunk"),
      num("usc.penalty_sign", &c.usc_penalty_sign, -1, 1, "+1 as written, -1 flipped"),
      num("usc.penalty_batch", &c.usc_penalty_batch, 0, 1 << 16, "penalty sub-batch P (0 = batch)"),
      num("usc.n_actions", &c.usc_n_actions, 1, 4096, "random actions per state"),
      flag("usc.log_mean_exp", &c.usc_log_mean_exp, "subtract log N from the logsumexp"),
      num("usc.penalty_margin", &c.usc_penalty_margin, -kInf, kInf, "hinge s(lse - z) at -margin (<= 0: off)"),
      num("usc.kappa", &c.usc_kappa, 1e-12, kInf, "delta = kappa tr(K)/M"),
      num("usc.z_eps", &c.usc_z_eps, 0, kInf, "z-score epsilon"),
      choice("usc.reference", &c.usc_reference, {"batch", "replay"}, "influence reference set"),
      num("usc.reference_size", &c.usc_reference_size, 1, 65536, "M for the replay reference"),
      num("usc.refine_n", &c.usc_refine_n, 0, 65536, "refined samples per update"),
      num("usc.refine_k", &c.usc_refine_k, 1, 1024, "confident neighbours"),
      num("usc.refine_beta", &c.usc_refine_beta, 0, kInf, "trust-region weight"),
      num("usc.refine_rho", &c.usc_refine_rho, 0, kInf, "trust-region deviation bound"),
      num("usc.refine_backtracks", &c.usc_refine_backtracks, 0, 64, "max step halvings"),
      num("usc.refine_steps", &c.usc_refine_steps, 1, 100, "Adam steps per refinement"),
      num("usc.refine_lr", &c.usc_refine_lr, 0, 1, "refinement Adam rate"),
  };
}

void set_field(AgentConfig& config, const std::string& key, const std::string& value) {
  for (auto& f : describe(config)) {
    if (f.name != key) continue;
    const std::string v = trim(value);
    switch (f.type) {
      case T::Int: {
        const double d = parse_number(key, v, true);
        check_range(f, d);
        *static_cast<int*>(f.ptr) = static_cast<int>(d);
        return;
      }
      case T::Double: {
        const double d = parse_number(key, v, false);
        check_range(f, d);
        *static_cast<double*>(f.ptr) = d;
        return;
      }
      case T::Bool:
        if (v == "true" || v == "1") *static_cast<bool*>(f.ptr) = true;
        else if (v == "false" || v == "0") *static_cast<bool*>(f.ptr) = false;
        else throw UscError(key + ": '" + v + "' is not a boolean (true or false)");
        return;
      case T::String:
      case T::AlgoName: {
        bool ok = false;
        for (auto& c : f.choices) ok |= (c == v);
        if (!ok) throw UscError(key + ": '" + v + "' is not one of " + join(f.choices));
        if (f.type == T::AlgoName) *static_cast<Algo*>(f.ptr) = parse_algo(v);
        else *static_cast<std::string*>(f.ptr) = v;
        return;
      }
      case T::IntList: {
        std::string t = v;
        if (!t.empty() && t.front() == '[') {
          if (t.back() != ']') throw UscError(key + ": '" + v + "' has no closing ]");
          t = t.substr(1, t.size() - 2);
        }
        std::vector<int> out;
        std::stringstream ss(t);
        std::string item;
        while (std::getline(ss, item, ',')) {
          const double d = parse_number(key, item, true);
          check_range(f, d);
          out.push_back(static_cast<int>(d));
        }
        if (out.empty()) throw UscError(key + ": empty list");
        *static_cast<std::vector<int>*>(f.ptr) = out;
        return;
      }
    }
  }
  throw UscError(key + ": unknown agent setting");
}

std::string get_field(AgentConfig& config, const std::string& key) {
  for (auto& f : describe(config)) {
    if (f.name != key) continue;
    std::ostringstream ss;
    switch (f.type) {
      case T::Int: ss << *static_cast<int*>(f.ptr); break;
      case T::Double: ss << *static_cast<double*>(f.ptr); break;
      case T::Bool: ss << (*static_cast<bool*>(f.ptr) ? "true" : "false"); break;
      case T::String: ss << *static_cast<std::string*>(f.ptr); break;
      case T::AlgoName: ss << to_string(*static_cast<Algo*>(f.ptr)); break;
      case T::IntList: {
        const auto& l = *static_cast<std::vector<int>*>(f.ptr);
        for (size_t i = 0; i < l.size(); ++i) ss << (i ? "," : "") << l[i];
      }
    }
    return ss.str();
  }
  throw UscError(key + ": unknown agent setting");
}

int usc_pool_size(const AgentConfig& c) {
  return c.usc_penalty_batch <= 0 || c.usc_penalty_batch >= c.batch ? c.batch : c.usc_penalty_batch;
}

void validate(const AgentConfig& c) {
  AgentConfig copy = c;
  // Every field within its documented range (a struct filled in code bypasses set_field).
  for (auto& f : describe(copy)) {
    if (f.type == T::Int) check_range(f, *static_cast<int*>(f.ptr));
    if (f.type == T::Double) check_range(f, *static_cast<double*>(f.ptr));
    if (f.type == T::IntList) {
      const auto& l = *static_cast<std::vector<int>*>(f.ptr);
      if (l.empty()) throw UscError(f.name + ": empty list");
      for (int v : l) check_range(f, v);
    }
    if (f.type == T::String) set_field(copy, f.name, *static_cast<std::string*>(f.ptr));
  }
  if (c.batch > c.replay_capacity) throw UscError("batch: larger than replay_capacity");
  if (c.usc_penalty_sign != 1.0 && c.usc_penalty_sign != -1.0)
    throw UscError("usc.penalty_sign: must be 1 or -1");
  const int pool = usc_pool_size(c);
  if (c.algo == Algo::USC && c.usc_refine_n > pool) throw UscError("usc.refine_n: larger than the penalty sub-batch");
  if (c.lambda_init > c.lambda_max) throw UscError("lambda.init: larger than lambda.max");
}

}  // namespace usc
