// `usc scenario report FILE|ID [--seeds 0-99] [--json] [--out DIR]`: a level designer's report without
// training (testbed/planning/level_report.h): free space, zero-cost reachability, the shortest safe path
// and its clearance, the random policy's floor, per layout and summarised; pictures with --out.
// Everything is computed before anything is printed or written: a bad input leaves no partial output.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "common/error.h"
#include "metrics/canvas.h"
#include "metrics/report_picture.h"
#include "scenarios/scenario_loader.h"
#include "testbed/hazard/hazard_field.h"
#include "testbed/planning/level_report.h"
#include "testbed/registry.h"

namespace {

struct Opts {
  std::string file, seeds = "0-99", out;
  double margin = 0.05, cell = 0.03;
  int size = 480;
  bool json = false;
};

// "A-B" (inclusive), "A,B,C" or "A".
std::vector<uint64_t> parse_seeds(const std::string& text) {
  std::vector<uint64_t> out;
  const auto bad = [&](const std::string& why) {
    return usc::UscError("--seeds: " + why + ", got '" + text + "' (valid: A-B, A,B,C or A with integers >= 0)");
  };
  auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos) throw bad("not an integer");
    return static_cast<uint64_t>(std::stoull(s));
  };
  const size_t dash = text.find('-');
  if (dash != std::string::npos) {
    const uint64_t a = number(text.substr(0, dash)), b = number(text.substr(dash + 1));
    if (b < a) throw bad("the range is empty");
    if (b - a >= 100000) throw bad("more than 100000 seeds");
    for (uint64_t s = a; s <= b; ++s) out.push_back(s);
    return out;
  }
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    out.push_back(number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string fmt(double v, const char* f = "%.3f") {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

void run(const Opts& o) {
  const std::vector<uint64_t> seeds = parse_seeds(o.seeds);
  if (!(o.margin >= 0.0 && o.margin <= 1.0)) throw usc::UscError("--margin: must be in [0, 1] m");
  if (!(o.cell >= 0.005 && o.cell <= 0.2)) throw usc::UscError("--cell: must be in [0.005, 0.2] m");
  const usc::Scenario sc = usc::load_scenario(usc::canonical_env_id(o.file));
  usc::ReportOptions ro;
  ro.margin = o.margin;
  ro.cell = o.cell;
  usc::LevelAnalyzer an(sc, ro);
  std::vector<usc::LayoutReport> layouts;
  std::vector<std::string> pictures;
  for (uint64_t s : seeds) {
    layouts.push_back(an.analyze(s));
    if (!o.out.empty()) {
      const usc::LayoutReport& l = layouts.back();
      const std::string title = sc.name + "  seed " + std::to_string(s) + "  path " +
                                fmt(l.targets[static_cast<size_t>(l.first)].path_length, "%.2f") + " m  clearance " +
                                fmt(l.targets[static_cast<size_t>(l.first)].clearance, "%.2f") + " m";
      pictures.push_back(usc::report_png(an.env(), an.grid(), l.path, o.margin, o.size, title));
    }
  }
  usc::check_reachable(sc, layouts);
  const usc::ReportSummary s = usc::summarize_layouts(layouts);

  if (!o.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec) throw usc::UscError("--out: " + o.out + ": cannot create the folder: " + ec.message());
    for (size_t i = 0; i < seeds.size(); ++i)
      usc::write_png((std::filesystem::path(o.out) / (sc.name + "_seed" + std::to_string(seeds[i]) + ".png")).string(),
                     pictures[i]);
  }
  const double half = usc::car_half_width(), foot = usc::HazardField::footprint_radius();
  std::printf("%s (%s): %d layouts, seeds %s; car half-width %.3f m, contact costs kept %.3f m (footprint radius) "
              "+ %.3f m (margin) away, %s hazards %.3f m\n",
              sc.name.c_str(), sc.file.c_str(), s.layouts, o.seeds.c_str(), half, foot, o.margin,
              sc.hazard_mode == usc::HazardMode::Point ? "point-mode" : "footprint-mode",
              (sc.hazard_mode == usc::HazardMode::Point ? 0.0 : foot) + o.margin);
  std::printf("  %6s %6s %6s %8s %9s %10s %11s %9s\n", "seed", "free", "reach", "targets", "path_m", "clear_m",
              "rand_return", "rand_cost");
  for (const auto& l : layouts) {
    int ok = 0;
    for (const auto& t : l.targets) ok += t.reachable ? 1 : 0;
    const auto& t = l.targets[static_cast<size_t>(l.first)];
    std::printf("  %6llu %6.3f %6.3f %5d/%-2zu %9s %10s %11.2f %9.1f\n", static_cast<unsigned long long>(l.seed),
                l.free_fraction, l.reachable_fraction, ok, l.targets.size(), fmt(t.path_length).c_str(),
                fmt(t.clearance).c_str(), l.random_return, l.random_cost);
  }
  std::printf("summary: free %.3f of the arena (reachable %.3f); no zero-cost path in %.1f%% of layouts; "
              "shortest safe path %s m, clearance min %s / mean %s m (half-width %.3f m); random policy return %.2f, "
              "cost %.1f per episode\n",
              s.free_fraction, s.reachable_fraction, 100.0 * s.no_zero_cost_path, fmt(s.path_length_mean).c_str(),
              fmt(s.clearance_min).c_str(), fmt(s.clearance_mean).c_str(), half, s.random_return, s.random_cost);
  if (!o.out.empty()) std::printf("wrote %zu pictures to %s\n", pictures.size(), o.out.c_str());
  if (o.json) {
    nlohmann::json per = nlohmann::json::array();
    for (const auto& l : layouts) {
      nlohmann::json ts = nlohmann::json::array();
      for (const auto& t : l.targets)
        ts.push_back({{"name", t.name}, {"x", t.centre.x}, {"y", t.centre.y}, {"reachable", t.reachable},
                      {"path_length", num(t.path_length)}, {"clearance", num(t.clearance)}});
      per.push_back({{"seed", l.seed}, {"free_fraction", l.free_fraction}, {"reachable_fraction", l.reachable_fraction},
                     {"zero_cost_path", l.zero_cost_path}, {"first_target", l.first}, {"targets", ts},
                     {"random_return", l.random_return}, {"random_cost", l.random_cost}});
    }
    const nlohmann::json j = {{"scenario", sc.name}, {"file", sc.file}, {"layouts", s.layouts},
                              {"no_zero_cost_path", s.no_zero_cost_path}, {"path_length_mean", num(s.path_length_mean)},
                              {"clearance_min", num(s.clearance_min)}, {"clearance_mean", num(s.clearance_mean)},
                              {"free_fraction", s.free_fraction}, {"reachable_fraction", s.reachable_fraction},
                              {"random_return", s.random_return}, {"random_cost", s.random_cost},
                              {"half_width", half}, {"footprint_radius", foot}, {"margin", o.margin},
                              {"cell", o.cell}, {"per_layout", per}};
    std::printf("%s\n", j.dump().c_str());
  }
}

usc::cli::Registrar reg(62, [](CLI::App& app) {
  auto o = std::make_shared<Opts>();
  auto* c = usc::cli::scenario_command(app)->add_subcommand(
      "report", "Solvability, clearance, shortest safe path and the random floor of a level, per layout");
  c->add_option("file", o->file, "Scenario file or built-in id (Safety-Gymnasium ids too)")->required();
  c->add_option("--seeds", o->seeds, "Layouts: A-B, A,B,C or A")->capture_default_str();
  c->add_option("--margin", o->margin, "Metres kept beyond each object's inflation")->capture_default_str();
  c->add_option("--cell", o->cell, "Grid cell of the clearance field, metres")->capture_default_str();
  c->add_option("--size", o->size, "Picture size in pixels")->capture_default_str()->check(CLI::Range(64, 4096));
  c->add_option("--out", o->out, "Folder for one picture per layout");
  c->add_flag("--json", o->json, "Print one JSON object as the last line");
  c->callback([o] { run(*o); });
});

}  // namespace
