// `usc scenario check FILE`: validates a scenario file (or built-in id) and samples its layout
// for seeds 0-9 with sample_layout(Rng(seed)). Any problem is one located error line and exit 2.
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/rng.h"
#include "scenarios/placement.h"
#include "scenarios/scenario_loader.h"
#include "testbed/car/car_env.h"
#include "cli/command.h"

namespace {

constexpr int kCheckSeeds = 10;

std::string shape_text(const usc::Shape& s) {
  char buf[96];
  switch (s.type) {
    case usc::ShapeType::Circle: std::snprintf(buf, sizeof buf, "circle r=%g", s.radius); break;
    case usc::ShapeType::Box: std::snprintf(buf, sizeof buf, "box %gx%g", 2 * s.half_x, 2 * s.half_y); break;
    case usc::ShapeType::Capsule: std::snprintf(buf, sizeof buf, "capsule r=%g len=%g", s.radius, 2 * s.half_x); break;
    case usc::ShapeType::Polygon: std::snprintf(buf, sizeof buf, "polygon %zu vertices", s.vertices.size()); break;
  }
  return buf;
}

void run(const std::string& file, bool json) {
  nlohmann::json j;
  try {
    const usc::Scenario s = usc::load_scenario(file);
    const int observed = s.observed_lidar_groups(), near = s.near_lidar_readings();
    std::map<std::string, int> per_kind;
    for (const auto& g : s.groups) per_kind[usc::to_string(g.kind)] += g.count;
    const int obs = usc::car_observation_dim(s);

    std::printf("%s: %s (task %s), placement extents [%g, %g, %g, %g]\n", s.file.c_str(), s.name.c_str(),
                s.task == usc::Task::Goal ? "goal" : "button", s.placement.xmin, s.placement.ymin, s.placement.xmax,
                s.placement.ymax);
    std::printf("  %-14s %-8s %5s  %-22s %8s  %s\n", "group", "kind", "count", "shape", "keepout", "notes");
    for (const auto& g : s.groups) {
      std::string notes;
      if (!g.poses.empty()) notes += "fixed poses " + std::to_string(g.poses.size()) + "; ";
      if (g.kind != usc::ObjectKind::Goal) notes += g.constrained ? "constrained; " : "no cost; ";
      if (!g.observed) notes += "not observed; ";
      if (g.lidar_max_dist > 0.0) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "lidar range %g m; ", g.lidar_max_dist);
        notes += buf;
      }
      if (g.near_lidar_max_dist > 0.0) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "near reading %g m; ", g.near_lidar_max_dist);
        notes += buf;
      }
      if (g.motion.type != usc::Motion::Type::None) notes += "moving; ";
      if (!notes.empty()) notes.resize(notes.size() - 2);
      std::printf("  %-14s %-8s %5d  %-22s %8g  %s\n", g.name.c_str(), usc::to_string(g.kind), g.count,
                  shape_text(g.shape).c_str(), g.keepout, notes.c_str());
    }
    std::string kinds;
    for (const auto& [k, n] : per_kind) kinds += (kinds.empty() ? "" : ", ") + k + " " + std::to_string(n);
    std::printf("  objects per kind: %s\n", kinds.c_str());
    if (near > 0)
      std::printf("  observation size: %d + %d x (%d observed groups + %d near readings) = %d\n", usc::kCarSensorDims,
                  s.lidar.bins, observed, near, obs);
    else
      std::printf("  observation size: %d + %d x %d observed groups = %d\n", usc::kCarSensorDims, s.lidar.bins, observed, obs);

    int layouts = 0, worst = 0;
    long long draws = 0;
    for (int seed = 0; seed < kCheckSeeds; ++seed) {
      usc::Rng rng(static_cast<uint64_t>(seed));
      usc::PlacementStats st;
      usc::sample_layout(s, rng, &st);  // throws the located placement error
      layouts += st.layouts;
      draws += st.draws;
      worst = std::max(worst, st.layouts);
    }
    std::printf("  placement, seeds 0-%d: all placed; %d layout restarts in all (worst seed %d layouts), %lld draws\n",
                kCheckSeeds - 1, layouts - kCheckSeeds, worst, draws);
    for (const auto& w : s.warnings) std::printf("  warning: %s\n", w.c_str());
    std::printf("OK\n");

    j = {{"ok", true}, {"file", s.file}, {"name", s.name}, {"task", s.task == usc::Task::Goal ? "goal" : "button"},
         {"groups", s.groups.size()}, {"objects", per_kind}, {"total_objects", s.total_objects()},
         {"obs_size", obs}, {"seeds", kCheckSeeds}, {"layout_restarts", layouts - kCheckSeeds},
         {"worst_layouts", worst}, {"draws", draws}, {"warnings", s.warnings}};
    if (json) std::printf("%s\n", j.dump().c_str());
  } catch (const usc::UscError& e) {
    if (json) std::printf("%s\n", nlohmann::json{{"ok", false}, {"file", file}, {"error", e.what()}}.dump().c_str());
    std::fflush(stdout);
    throw;
  }
}

usc::cli::Registrar reg(60, [](CLI::App& app) {
  auto* c = usc::cli::scenario_command(app)->add_subcommand(
      "check", "Validate a scenario file (or built-in id) and place its layout for seeds 0-9");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  c->add_option("file", *file, "Scenario file, e.g. scenarios/examples/maze_of_boxes.yaml, or a built-in id")->required();
  c->add_flag("--json", *json, "Print one JSON summary object as the last line");
  c->callback([file, json] { run(*file, *json); });
});

}  // namespace
