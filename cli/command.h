#pragma once
// Each `usc` subcommand lives in its own file cli/cmd_<name>.cpp and registers itself:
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

// Checks on integer options that CLI11 2.1 would otherwise wrap or saturate ("-1" into an unsigned
// seed becomes 2^64 - 1): one-line messages such as "--seed: must be >= 0, got -1".
CLI::Validator seed_check();                       // an integer in [0, 2^64 - 1]
CLI::Validator integer_at_least(long long min);    // an integer >= min that fits a 32-bit int

// Before CLI11 parses: an unknown command or a leading unknown option gets a message that names it
// ("unknown command 'trian' (valid: ...)"). Throws CLI::ValidationError-free UscError; returns normally otherwise.
void check_command_path(const CLI::App& app, int argc, char** argv);

// The shared `usc bench` parent command (created on first use).
CLI::App* bench_command(CLI::App& app);
// The shared `usc scenario` parent command (created on first use).
CLI::App* scenario_command(CLI::App& app);
// The shared `usc sweep` parent command (created on first use).
CLI::App* sweep_command(CLI::App& app);

// Thrown by a command that finished its work but must end with a non-zero exit code (a sweep
// with failed items): main exits with `code` without printing an error.
struct ExitCode {
  int code;
};

}  // namespace usc::cli
