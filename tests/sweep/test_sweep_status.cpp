// Tests sweep/sweep_status.{h,cpp}: the state of each item and, for one that has begun, how far it got
// (the last row of its progress.csv and the newest checkpoint), on hand-made sweep folders.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sweep/sweep_grid.h"
#include "sweep/sweep_item.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_status.h"
#include "tests/sweep/fresh_dir.h"
#include "train/checkpoint_store.h"

namespace usc {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) { return fresh_sweep_dir("status", name); }

const char* kHeader = "TotalEnvSteps,Episodes,Metrics/EpRet,Metrics/EpCost\n";

std::string row(long long step) { return std::to_string(step) + ",1,2.5,0\n"; }

TEST(SweepStatus, LastLoggedStepIsTheLastCompleteRow) {
  const std::string d = fresh_dir("rows");
  const std::string f = d + "/progress.csv";
  EXPECT_EQ(last_logged_step(f), -1) << "no file";
  std::ofstream(f) << kHeader;
  EXPECT_EQ(last_logged_step(f), -1) << "the header only";
  std::ofstream(f) << kHeader << row(1000) << row(2000);
  EXPECT_EQ(last_logged_step(f), 2000);
  std::ofstream(f) << kHeader << row(1000) << row(2000) << "30";  // a row still being written
  EXPECT_EQ(last_logged_step(f), 2000);
  {
    std::ofstream out(f);  // longer than the 4 KB tail the reader looks at
    out << kHeader;
    for (long long s = 1000; s <= 3000000; s += 1000) out << row(s);
  }
  EXPECT_EQ(last_logged_step(f), 3000000);
  std::ofstream(f) << "not,a,progress,file\nx,y\n";
  EXPECT_EQ(last_logged_step(f), -1);
  fs::remove_all(d);
}

TEST(SweepStatus, ABegunItemSaysItsLoggedStepAndItsCheckpoint) {
  const std::string d = fresh_dir("items");
  const SweepManifest m = plan_sweep(parse_grid("name: t\nenvs: [CarGoal1]\nagents: [sc]\nseeds: [0, 1, 2]\nsteps: 5000\n",
                                                "g.yaml"));
  ASSERT_EQ(m.items.size(), 3u);
  write_manifest(m, d);
  // Item 0 is done; item 1 was interrupted at step 3500 after a checkpoint at 3000; item 2 never began.
  const ItemPaths done = item_paths(d, m.items[0]), cut = item_paths(d, m.items[1]);
  fs::create_directories(done.run);
  std::ofstream(done.result) << "{}";
  std::ofstream(done.run + "/progress.csv") << kHeader << row(5000);
  fs::create_directories(cut.run);
  std::ofstream(cut.run + "/progress.csv") << kHeader << row(3000) << row(3500);
  CheckpointStore store(cut.run);
  for (int64_t s : {2000, 3000})
    store.write(s, [](const std::string& tmp) { std::ofstream(tmp + "/agent.bin") << "x"; }, 2);

  const SweepStatus st = sweep_status(d, m);
  ASSERT_EQ(st.items.size(), 3u);
  EXPECT_EQ(st.done, 1);
  EXPECT_EQ(st.pending, 2);
  EXPECT_EQ(st.items[0].state, "done");
  EXPECT_EQ(st.items[0].logged_step, -1) << "a done item reports no progress";
  EXPECT_EQ(st.items[1].state, "pending");
  EXPECT_EQ(st.items[1].logged_step, 3500);
  EXPECT_EQ(st.items[1].checkpoint_step, 3000) << "a resume starts from the newest checkpoint";
  EXPECT_EQ(st.items[2].logged_step, -1);
  EXPECT_EQ(st.items[2].checkpoint_step, -1);
  fs::remove_all(d);
}

}  // namespace
}  // namespace usc
