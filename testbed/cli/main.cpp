// The `usc` command-line program: collects the self-registered subcommands and runs one.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <utility>
#include <vector>

#include "common/error.h"
#include "testbed/cli/command.h"

namespace usc::cli {
namespace {
std::vector<std::pair<int, Installer>>& installers() {
  static std::vector<std::pair<int, Installer>> v;
  return v;
}
}  // namespace

Registrar::Registrar(int order, Installer f) { installers().emplace_back(order, std::move(f)); }

CLI::App* bench_command(CLI::App& app) {
  for (auto* s : app.get_subcommands([](CLI::App* a) { return a->get_name() == "bench"; })) return s;
  auto* b = app.add_subcommand("bench", "Measure speed: env steps/s, agent updates/s");
  b->require_subcommand(1);
  return b;
}

CLI::App* scenario_command(CLI::App& app) {
  for (auto* s : app.get_subcommands([](CLI::App* a) { return a->get_name() == "scenario"; })) return s;
  auto* c = app.add_subcommand("scenario", "Validate and render scenario files");
  c->require_subcommand(1);
  return c;
}

}  // namespace usc::cli

int main(int argc, char** argv) {
  CLI::App app{"usc: a testbed for safe reinforcement learning (Uncertain Safety Critic and baselines)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every command");
  auto& inst = usc::cli::installers();
  std::stable_sort(inst.begin(), inst.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, f] : inst) f(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "usc: error: " << e.what() << "\n";
    std::cerr << "Run with --help for usage.\n";
    return 2;
  } catch (const usc::UscError& e) {
    std::cerr << "usc: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "usc: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
