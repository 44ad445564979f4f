#pragma once
// Each `usc` subcommand lives in its own file testbed/cli/cmd_<name>.cpp and registers itself:
//   static usc::cli::Registrar reg(30, [](CLI::App& app) { auto* c = app.add_subcommand(...); ... });
// `order` sorts the help listing. Commands print human text by default; with --json the last
// line of standard output is one JSON object. Errors: throw usc::UscError; main prints
// "usc: error: <message>" on one line and exits 2.
#include <CLI/CLI.hpp>

#include <functional>

namespace usc::cli {

using Installer = std::function<void(CLI::App&)>;

struct Registrar {
  Registrar(int order, Installer f);
};

// The shared `usc bench` parent command (created on first use).
CLI::App* bench_command(CLI::App& app);
// The shared `usc scenario` parent command (created on first use).
CLI::App* scenario_command(CLI::App& app);

}  // namespace usc::cli
