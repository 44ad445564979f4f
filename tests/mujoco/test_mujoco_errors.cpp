// MuJoCo's errors become exceptions; missing and malformed model files give one clear UscError;
// the registry hooks; model sharing.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <fstream>
#include <string>
#include <thread>

#include "common/error.h"
#include "testbed/mujoco/fetch_reach_env.h"
#include "testbed/mujoco/half_cheetah_env.h"
#include "testbed/mujoco/mujoco_envs.h"
#include "testbed/mujoco/mujoco_errors.h"
#include "testbed/mujoco/mujoco_model.h"
#include "tests/scoped_env.h"

namespace usc {
namespace {

std::string temp_dir() {
  char tmpl[] = "/tmp/usc_mujoco_test_XXXXXX";
  const char* d = mkdtemp(tmpl);
  if (!d) throw std::runtime_error("mkdtemp failed");
  return d;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UscError& e) {
    return e.what();
  }
  return "";
}

TEST(MujocoErrors, UserErrorBecomesException) {
  install_mujoco_handlers();
  try {
    mju_error("something broke");
    FAIL() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("something broke"), std::string::npos);
  }
}

TEST(MujocoErrors, BrokenModelThrowsFromInsideMjStep) {
  // Compiles, but its 400-number stack is too small for a step with contacts: MuJoCo 2.2 would
  // print and exit(1); our handler throws instead.
  const ModelPtr m = load_mujoco_model_from_string(
      "<mujoco><size nstack=\"400\"/><worldbody><geom type=\"plane\" size=\"1 1 1\"/>"
      "<body pos=\"0 0 0.1\"><freejoint/><geom type=\"box\" size=\"0.1 0.1 0.1\"/></body>"
      "<body pos=\"0 0 0.35\"><freejoint/><geom type=\"box\" size=\"0.1 0.1 0.1\"/></body>"
      "</worldbody></mujoco>",
      "tiny_stack.xml");
  DataPtr d = make_mujoco_data(m.get());
  try {
    for (int i = 0; i < 100; ++i) mj_step(m.get(), d.get());
    FAIL() << "no MuJoCo error";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo error"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("tack"), std::string::npos) << e.what();
  }
  // The same mjData works again after a reset (on a model with enough stack it would step on).
  mj_resetData(m.get(), d.get());
  EXPECT_EQ(d->time, 0.0);
}

TEST(MujocoErrors, MissingModelFileNamesThePath) {
  const std::string msg = message_of([] { load_mujoco_model("/nonexistent/dir/half_cheetah.xml"); });
  EXPECT_NE(msg.find("/nonexistent/dir/half_cheetah.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot load MuJoCo model"), std::string::npos) << msg;
}

TEST(MujocoErrors, MalformedModelFileNamesPathAndMujocoMessage) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/broken.xml";
  write(path, "<mujoco>\n<worldbody>\n<body>\n<joint type=\"hinge\" range=\"0 1\"/>\n<geom size=\"0.1\"/>\n"
              "</body>\n</worldbody>\n</mujoco>\n");
  const std::string msg = message_of([&] { load_mujoco_model(path); });
  EXPECT_EQ(msg.rfind(path + ":4: ", 0), 0u) << msg;              // file and line of the joint
  EXPECT_NE(msg.find("limited"), std::string::npos) << msg;   // MuJoCo 2.2: range needs limited
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;          // one line
  write(path, "<mujoco><worldbody><geom size=\"0.1\"></worldbody>");   // not XML
  const std::string msg2 = message_of([&] { load_mujoco_model(path); });
  EXPECT_NE(msg2.find(path), std::string::npos) << msg2;
  EXPECT_GT(msg2.size(), path.size() + 30) << msg2;    // carries MuJoCo's reason
  std::remove(path.c_str());
  rmdir(dir.c_str());
}

TEST(MujocoErrors, ModelDirOverrideAndBrokenFileThroughTheFactory) {
  const std::string dir = temp_dir();
  ScopedEnv env("USC_MODEL_DIR", dir);
  EXPECT_EQ(mujoco_model_dir(), dir);
  // Missing file in the override directory.
  std::string msg = message_of([] { make_mujoco_env("HalfCheetahVelocity"); });
  EXPECT_NE(msg.find(dir + "/half_cheetah.xml"), std::string::npos) << msg;
  // A valid MJCF that is not a cheetah.
  write(dir + "/half_cheetah.xml", "<mujoco><worldbody><body><freejoint/><geom size=\"0.1\"/></body></worldbody></mujoco>");
  msg = message_of([] { make_mujoco_env("HalfCheetahVelocity"); });
  EXPECT_NE(msg.find("not a half-cheetah model"), std::string::npos) << msg;
  write(dir + "/fetch_reach_safe.xml", "<mujoco><worldbody><geom size=\"0.1\"/></worldbody></mujoco>");
  msg = message_of([] { make_mujoco_env("FetchReachSafe"); });
  EXPECT_NE(msg.find("robot0:grip"), std::string::npos) << msg;
  std::remove((dir + "/half_cheetah.xml").c_str());
  std::remove((dir + "/fetch_reach_safe.xml").c_str());
  rmdir(dir.c_str());
}

TEST(MujocoEnvs, RegistryHooks) {
  EXPECT_EQ(mujoco_env_ids(), (std::vector<std::string>{"HalfCheetahVelocity", "FetchReachSafe"}));
  EXPECT_EQ(make_mujoco_env("CarGoal1"), nullptr);
  EXPECT_EQ(make_mujoco_env(""), nullptr);
  for (const auto& id : mujoco_env_ids()) {
    auto env = make_mujoco_env(id);
    ASSERT_NE(env, nullptr) << id;
    EXPECT_EQ(env->spec().id, id);
    EXPECT_GT(env->spec().cost_limit, 0.0);
  }
}

TEST(MujocoEnvs, OneSharedModelPerFile) {
  HalfCheetahEnv a, b;
  EXPECT_EQ(a.model(), b.model());
  EXPECT_NE(a.data(), b.data());
  FetchReachEnv c, d;
  EXPECT_EQ(c.model(), d.model());
  EXPECT_NE(c.model(), a.model());
}

TEST(MujocoEnvs, ConcurrentFirstLoadsShareOneModel) {
  // A fresh model directory, so the first load really happens inside the threads.
  const std::string dir = temp_dir();
  {
    std::ifstream in(std::string(USC_SOURCE_DIR) + "/models/half_cheetah.xml");
    std::ofstream(dir + "/half_cheetah.xml") << in.rdbuf();
  }
  ScopedEnv env("USC_MODEL_DIR", dir);
  std::vector<ModelPtr> got(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) threads.emplace_back([&got, i] { got[i] = shared_mujoco_model("half_cheetah.xml"); });
  for (auto& t : threads) t.join();
  for (int i = 0; i < 4; ++i) {
    ASSERT_NE(got[i], nullptr);
    EXPECT_EQ(got[i].get(), got[0].get());
  }
  std::remove((dir + "/half_cheetah.xml").c_str());
  rmdir(dir.c_str());
}

}  // namespace
}  // namespace usc
