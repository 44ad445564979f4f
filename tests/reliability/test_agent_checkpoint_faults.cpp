// The agent's own checkpoint reader (agent.bin) on damaged files, below the run's manifest check:
// a truncated file at any length and single flipped bytes either load or give a UscError naming
// the file; nothing crashes, and an agent that loaded a flipped file still runs.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "agents/agent.h"
#include "agents/agent_config.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/rng.h"
#include "tests/reliability/usc_process.h"

namespace fs = std::filesystem;
using namespace usc;

namespace {

AgentConfig small_config(Algo algo) {
  AgentConfig c;
  c.algo = algo;
  c.obs_dim = 5;
  c.act_dim = 2;
  c.actor_hidden = {8};
  c.critic_hidden = {8};
  c.batch = 16;
  c.replay_capacity = 64;
  c.usc_refine_n = 4;
  c.usc_penalty_batch = 8;
  c.lambda_window = 4;
  return c;
}

// An agent with some history: replay filled, a few updates, a few episode ends.
std::unique_ptr<Agent> trained_agent(const AgentConfig& c) {
  auto a = make_agent(c, 7);
  Rng rng(1);
  float o[5], o2[5], act[2];
  for (int i = 0; i < 40; ++i) {
    for (float& x : o) x = static_cast<float>(rng.uniform(-1, 1));
    for (float& x : o2) x = static_cast<float>(rng.uniform(-1, 1));
    a->random_action(act);
    a->store(o, act, static_cast<float>(rng.uniform()), static_cast<float>(i % 3 == 0), o2, i % 10 == 9);
  }
  for (int i = 0; i < 5; ++i) a->update();
  for (int e = 0; e < 6; ++e) a->end_episode(e * 0.5);
  return a;
}

std::string write_bytes(const std::string& path, const std::string& bytes) {
  // A new file each time: truncating and rewriting one makes ext4 flush it to disk (auto_da_alloc).
  fs::remove(path);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// Loads `bytes` into a fresh agent: "" when it loaded, else the UscError message. Other exceptions fail.
std::string try_load(const AgentConfig& c, const std::string& path, const std::string& bytes,
                     std::unique_ptr<Agent>* loaded = nullptr) {
  write_bytes(path, bytes);
  auto a = make_agent(c, 99);
  try {
    a->load(path);
  } catch (const UscError& e) {
    return e.what()[0] ? e.what() : "(empty message)";
  } catch (const std::exception& e) {
    ADD_FAILURE() << "non-UscError from load: " << e.what();
    return "other";
  }
  if (loaded) *loaded = std::move(a);
  return "";
}

// Drives a loaded agent through act/update/end_episode: corrupt state must not crash it.
void exercise(Agent& a) {
  float o[5] = {0.1f, -0.2f, 0.3f, 0.f, 1.f}, act[2];
  a.act(o, true, act);
  a.act(o, false, act);
  if (a.replay_size() >= 16) a.update();
  for (int e = 0; e < 5; ++e) a.end_episode(1.0);
}

size_t find_tag(const std::string& bytes, const std::string& name) {
  std::string t(4, '\0');
  const uint32_t n = static_cast<uint32_t>(name.size());
  std::memcpy(t.data(), &n, 4);
  t += name;
  return bytes.find(t);
}

class AgentCheckpointFaults : public ::testing::TestWithParam<Algo> {};

}  // namespace

TEST_P(AgentCheckpointFaults, TruncatedAtAnyLengthIsAClearError) {
  const AgentConfig c = small_config(GetParam());
  const std::string dir = reltest::scratch_dir(std::string("agent_trunc_") + to_string(GetParam()));
  const std::string good = dir + "/good.bin";
  trained_agent(c)->save(good, /*with_replay=*/true);
  const std::string bytes = read_file(good);
  ASSERT_GT(bytes.size(), 1000u);
  ASSERT_EQ(try_load(c, dir + "/copy.bin", bytes), "");  // the intact file loads
  int tried = 0;
  for (size_t len = 0; len < bytes.size(); len += (len < 600 ? 1 : 211)) {
    const std::string why = try_load(c, dir + "/t.bin", bytes.substr(0, len));
    ++tried;
    ASSERT_NE(why, "") << "a file truncated to " << len << " of " << bytes.size() << " bytes loaded";
    EXPECT_NE(why.find(dir + "/t.bin"), std::string::npos) << why;
  }
  EXPECT_GT(tried, 600);
  // Trailing garbage is refused too.
  EXPECT_NE(try_load(c, dir + "/t.bin", bytes + "x").find("trailing bytes"), std::string::npos);
  fs::remove_all(dir);
}

TEST_P(AgentCheckpointFaults, FlippedBytesLoadCleanlyOrAreRejected) {
  const AgentConfig c = small_config(GetParam());
  const std::string dir = reltest::scratch_dir(std::string("agent_flip_") + to_string(GetParam()));
  const std::string good = dir + "/good.bin";
  trained_agent(c)->save(good, true);
  const std::string bytes = read_file(good);
  Rng rng(2024);
  int rejected = 0, loaded = 0;
  for (int i = 0; i < 300; ++i) {
    std::string b = bytes;
    // Flip one byte, in the header and field tags more often than in the float payload.
    const size_t pos = i % 2 ? rng.below(std::min<size_t>(b.size(), 400)) : rng.below(b.size());
    b[pos] = static_cast<char>(b[pos] ^ (1 + rng.below(255)));
    std::unique_ptr<Agent> a;
    const std::string why = try_load(c, dir + "/f.bin", b, &a);
    if (why.empty()) {
      ++loaded;
      exercise(*a);  // must not crash (ASan builds catch out-of-bounds use)
    } else {
      ++rejected;
      EXPECT_NE(why.find(dir + "/f.bin: "), std::string::npos) << why;
    }
  }
  EXPECT_GT(rejected, 50);
  EXPECT_GT(loaded, 50);  // most payload bytes are plain floats: no checksum at this level (the manifest has one)
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Agents, AgentCheckpointFaults, ::testing::Values(Algo::SC, Algo::USC),
                         [](const ::testing::TestParamInfo<Algo>& i) {
                           return std::string(i.param == Algo::SC ? "sc" : "usc");
                         });

// Finding F2 (docs/reliability.md): the Lagrange window's counters were
// read without a range check, so a corrupt position later indexed past the window.
TEST(AgentCheckpointCorruptFields, OutOfRangeLambdaWindowPositionIsRejected) {
  const AgentConfig c = small_config(Algo::SC);
  const std::string dir = reltest::scratch_dir("agent_lambda_pos");
  trained_agent(c)->save(dir + "/good.bin", true);
  std::string bytes = read_file(dir + "/good.bin");
  const size_t at = find_tag(bytes, "lambda");
  ASSERT_NE(at, std::string::npos);
  const size_t pos_field = at + 4 + 6 + 8 + 8;  // tag, lambda (f64), count (i64), then pos (i64)
  const int64_t huge = 1 << 20;
  std::memcpy(bytes.data() + pos_field, &huge, 8);
  const std::string why = try_load(c, dir + "/bad.bin", bytes);
  EXPECT_NE(why, "") << "a window position of " << huge << " (window " << c.lambda_window << ") was accepted";
  EXPECT_NE(why.find("lambda"), std::string::npos) << why;
  fs::remove_all(dir);
}
