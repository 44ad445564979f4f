// Golden outputs: stored reference hashes of behaviour (tests/golden/hashes.txt), so any change of
// behaviour is seen and must be meant. The determinism matrix only checks that a build repeats
// itself; this checks that it repeats what was committed. Two families of lines:
//   rollout <env>  the trajectory hash of a 400-step random rollout (seed 3) of every env
//   agent <algo>   the parameter hash and lambda of every agent after a fixed stream of 400 transitions
//                  and 144 updates (defaults otherwise), on synthetic data (no env)
// Float results depend on the instruction set and compiler (FMA contraction, the AVX-512 GEMM), so
// every line is keyed by the build flavour (build_flavour() below). A flavour without lines skips
// with a message. After a change of behaviour that is meant, regenerate with scripts/golden.sh and
// say why in the commit (docs/testing.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "agents/agent_config.h"
#include "common/atomic_file.h"
#include "common/hash.h"
#include "common/rng.h"
#include "testbed/registry.h"
#include "testbed/rollout.h"
#include "tests/golden_lines.h"

namespace usc {
namespace {

const std::string& kGoldenFile = golden_file();

// Compiler and instruction set: what decides the float results of a deterministic run.
std::string build_flavour() {
  std::string f;
#if defined(__clang__)
  f = "clang-" + std::to_string(__clang_major__);
#elif defined(__GNUC__)
  f = "gcc-" + std::to_string(__GNUC__);
#else
  f = "cc";
#endif
#if defined(__AVX512F__)
  f += "/avx512";
#elif defined(__AVX2__) && defined(__FMA__)
  f += "/avx2-fma";
#elif defined(__x86_64__)
  f += "/x86-64";
#else
  f += "/other";
#endif
#if defined(__SANITIZE_ADDRESS__)
  f += "/asan";
#endif
  return f;
}

// The same flavour on a named CPU (-march=native's, from CMake): GCC tunes vector code per CPU, so two CPUs with
// AVX-512 can differ (measured: usc and usc-nr on a rocketlake-tuned build against the generic avx512 lines).
// Lines of the CPU come first; a CPU without lines of its own is checked against the flavour's.
std::string cpu_flavour() {
#if defined(USC_NATIVE_ARCH)
  const std::string arch = USC_NATIVE_ARCH;
  if (!arch.empty()) return build_flavour() + "/" + arch;
#endif
  return build_flavour();
}

using Lines = std::map<std::string, std::string>;   // "rollout CarGoal1" -> hash

std::string rollout_line(const std::string& env_id) {
  auto env = make_env(env_id);
  RolloutOptions o;
  o.seed = 3;
  o.steps = 400;
  o.policy = RolloutPolicy::Random;
  return run_rollout(*env, o).hash;
}

// A fixed synthetic stream: observations from their own RNG, the agent's own actions (CSC's filter
// included), a reward and a cost that depend on both, episodes of 25 steps.
std::string agent_line(Algo algo) {
  constexpr int kObs = 12, kAct = 2, kSteps = 400;
  AgentConfig cfg;
  cfg.algo = algo;
  cfg.obs_dim = kObs;
  cfg.act_dim = kAct;
  cfg.warmup_steps = 100;
  cfg.update_after = 256;    // one full batch (256) stored
  cfg.cost_limit = 2.0;
  cfg.lambda_lr = 0.05;
  cfg.lambda_window = 2;
  auto agent = make_agent(cfg, 11);
  Rng env_rng(5, 0);
  std::vector<float> obs(kObs), next(kObs), act(kAct);
  for (auto& v : obs) v = static_cast<float>(env_rng.normal());
  double episode_cost = 0.0;
  agent->begin_episode();
  for (int t = 0; t < kSteps; ++t) {
    if (t < cfg.warmup_steps) agent->random_action(act.data());
    else agent->act(obs.data(), true, act.data());
    for (auto& v : next) v = static_cast<float>(0.8 * env_rng.normal());
    const float reward = obs[0] * act[0] - 0.1f * act[1] * act[1];
    const float cost = obs[1] + act[1] > 0.5f ? 1.0f : 0.0f;
    const bool end = (t + 1) % 25 == 0;
    agent->store(obs.data(), act.data(), reward, cost, next.data(), false);
    episode_cost += cost;
    obs = next;
    if (t >= cfg.update_after) agent->update();
    if (end) {
      agent->end_episode(episode_cost);
      episode_cost = 0.0;
      agent->begin_episode();
    }
  }
  Hasher h;
  h.u64(agent->parameter_hash());
  h.f64(agent->lambda());
  return h.hex();
}

// USC_GOLDEN_WRITE=1 (scripts/golden.sh): replace this flavour's lines of `family` and keep the rest.
bool write_mode() {
  const char* w = std::getenv("USC_GOLDEN_WRITE");
  return w != nullptr && std::strcmp(w, "1") == 0;
}

// The stored lines of this flavour whose key starts with `family`.
Lines stored(const std::string& flavour, const std::string& family, std::vector<std::string>* others) {
  Lines out;
  const std::string text = write_mode() && !std::ifstream(kGoldenFile) ? std::string() : read_file(kGoldenFile);
  for (const GoldenEntry& e : golden_entries(text)) {
    if (!e.parsed || e.flavour != flavour || e.family != family) {
      if (others) others->push_back(e.text);
      continue;
    }
    out[e.key] = e.hash;
  }
  return out;
}

void write_lines(const std::string& flavour, const std::string& family, const Lines& now) {
  std::vector<std::string> keep;
  stored(flavour, family, &keep);
  std::vector<std::string> lines;
  for (const auto& l : keep)
    if (!l.empty()) lines.push_back(l);
  for (const auto& [k, v] : now) lines.push_back(flavour + " " + family + " " + k + " " + v);
  // Comments first, then the data lines sorted: a regenerated file diffs line by line.
  std::stable_partition(lines.begin(), lines.end(), [](const std::string& l) { return l[0] == '#'; });
  const auto data = std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l[0] != '#'; });
  std::sort(data, lines.end());
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  write_file_atomic(kGoldenFile, text);
}

void check(const std::string& family, const Lines& now) {
  const std::string flavour = cpu_flavour();
  if (write_mode()) {
    write_lines(flavour, family, now);
    std::printf("golden: wrote %zu '%s' lines for %s\n", now.size(), family.c_str(), flavour.c_str());
    return;
  }
  Lines want = stored(flavour, family, nullptr);
  const bool own_block = !want.empty() && flavour != build_flavour();
  if (want.empty()) want = stored(build_flavour(), family, nullptr);
  if (want.empty())
    GTEST_SKIP() << "no golden '" << family << "' lines for build flavour " << flavour << " in " << kGoldenFile
                 << "; scripts/golden.sh records them";
  std::string diff, unrecorded;
  for (const auto& [k, v] : now) {
    const auto it = want.find(k);
    // A CPU's own block may lack a key whose behaviour was meant to change on another CPU (its old line was
    // dropped, not guessed): said, not failed, until scripts/golden.sh runs on that CPU.
    if (it == want.end() && own_block) unrecorded += " " + k;
    else if (it == want.end()) diff += "  new " + k + " " + v + "\n";
    else if (it->second != v) diff += "  " + k + ": stored " + it->second + ", now " + v + "\n";
  }
  if (!unrecorded.empty())
    std::printf("golden: no '%s' line for%s on %s yet; scripts/golden.sh records them\n", family.c_str(),
                unrecorded.c_str(), flavour.c_str());
  for (const auto& [k, v] : want)
    if (!now.count(k)) diff += "  gone " + k + "\n";
  EXPECT_TRUE(diff.empty()) << "behaviour differs from the golden hashes (" << flavour << "):\n" << diff
                            << "If the change is meant, run scripts/golden.sh and say why in the commit.";
}

TEST(Golden, RolloutOfEveryEnv) {
  Lines now;
  for (const auto& e : list_envs()) now[e.id] = rollout_line(e.id);
  now["examples/maze_of_boxes.yaml"] = rollout_line(std::string(USC_SOURCE_DIR) + "/scenarios/examples/maze_of_boxes.yaml");
  check("rollout", now);
}

TEST(Golden, ParametersOfEveryAgentAfterAFixedStream) {
  Lines now;
  for (Algo a : {Algo::DDPG, Algo::SC, Algo::CSC, Algo::USC_NR, Algo::USC}) now[to_string(a)] = agent_line(a);
  check("agent", now);
}

}  // namespace
}  // namespace usc
