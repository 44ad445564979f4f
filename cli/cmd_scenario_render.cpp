// `usc scenario render FILE --seed S --out PNG [--size PX]`: draws the layout the env samples
// for that seed (the same CarEnv reset as training uses), with every object, the goal and the car.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "metrics/render.h"
#include "metrics/scene.h"
#include "testbed/car/car_env.h"
#include "cli/command.h"
#include "testbed/registry.h"

namespace {
struct Opts {
  std::string file, out, title;
  uint64_t seed = 0;
  int size = 640;
  double margin = usc::kArenaMargin;
  bool json = false;
};

usc::cli::Registrar reg(41, [](CLI::App& app) {
  auto o = std::make_shared<Opts>();  // owned by the callback: no leak at exit (LeakSanitizer)
  auto* c = usc::cli::scenario_command(app)->add_subcommand("render", "Draw a scenario's layout for a seed as PNG");
  c->add_option("FILE", o->file, "Scenario file or built-in id (e.g. CarGoal1)")->required();
  c->add_option("--seed", o->seed, "Seed of the env reset (layout)")->capture_default_str()->check(usc::cli::seed_check());
  c->add_option("--out", o->out, "Output PNG path")->required();
  c->add_option("--size", o->size, "Picture width and height in pixels")->capture_default_str()->check(CLI::Range(64, 8192));
  c->add_option("--margin", o->margin, "Metres shown around the placement extents")->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  c->add_option("--title", o->title, "Title (default: id and seed)");
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] {
    auto env = usc::make_env(o->file);
    auto* car = env->car_env();
    if (!car) throw usc::UscError(o->file + ": not a car scenario; only car levels have a layout to draw");
    car->reset(o->seed);
    const usc::Scene scene = usc::scene_from_env(*car);
    const std::string title =
        o->title.empty() ? car->scenario().name + "  seed " + std::to_string(o->seed) : o->title;
    const std::string png = usc::layout_png(scene, usc::arena_extents(car->scenario(), o->margin), o->size, title);
    const auto parent = std::filesystem::path(o->out).parent_path();
    std::error_code ec;
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    usc::write_png(o->out, png);
    std::printf("wrote %s (%dx%d): %s seed %llu, %zu objects\n", o->out.c_str(), o->size, o->size,
                car->scenario().name.c_str(), static_cast<unsigned long long>(o->seed), scene.objects.size());
    if (o->json)
      std::printf("%s\n", nlohmann::json{{"out", o->out}, {"width", o->size}, {"height", o->size},
                                         {"scenario", car->scenario().name}, {"seed", o->seed},
                                         {"objects", scene.objects.size()}}.dump().c_str());
  });
});
}  // namespace
