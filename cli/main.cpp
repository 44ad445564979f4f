// The `usc` command-line program: collects the self-registered subcommands and runs one.
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <utility>
#include <vector>

#include "common/error.h"
#include "cli/command.h"

namespace usc::cli {
namespace {
std::vector<std::pair<int, Installer>>& installers() {
  static std::vector<std::pair<int, Installer>> v;
  return v;
}
}  // namespace

Registrar::Registrar(int order, Installer f) { installers().emplace_back(order, std::move(f)); }

CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        const bool digits = !v.empty() && v.size() <= 20 && v.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || (v.size() == 20 && v > "18446744073709551615"))
          return "must be >= 0, got " + v + (digits ? " (larger than 2^64 - 1)" : "");
        return {};
      },
      "SEED");
}

CLI::Validator integer_at_least(long long min) {
  return CLI::Validator(
      [min](std::string& v) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long x = std::strtoll(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || errno == ERANGE) return "not an integer: " + v;
        if (x < min) return "must be >= " + std::to_string(min) + ", got " + v;
        if (x > 2147483647LL) return "must be <= 2147483647, got " + v;
        return {};
      },
      "INT");
}

void check_command_path(const CLI::App& app, int argc, char** argv) {
  const CLI::App* level = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto subs = level->get_subcommands([](const CLI::App*) { return true; });
    if (subs.empty()) return;  // a leaf command: CLI11 checks its options
    if (a == "-h" || a == "--help" || a == "--help-all") return;
    std::string valid;
    const CLI::App* next = nullptr;
    for (const auto* s : subs) {
      valid += (valid.empty() ? "" : ", ") + s->get_name();
      if (s->get_name() == a) next = s;
    }
    const std::string where = level == &app ? "" : " of '" + level->get_name() + "'";
    if (!next) {
      if (!a.empty() && a[0] == '-')
        throw usc::UscError("unknown option '" + a + "': give a command first (valid commands" + where + ": " + valid + ")");
      throw usc::UscError("unknown command '" + a + "'" + where + " (valid: " + valid + ")");
    }
    level = next;
  }
}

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

CLI::App* sweep_command(CLI::App& app) {
  for (auto* s : app.get_subcommands([](CLI::App* a) { return a->get_name() == "sweep"; })) return s;
  auto* c = app.add_subcommand("sweep", "Plan, run (locally or on Slurm), watch and collect grids of runs");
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
    usc::cli::check_command_path(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "usc: error: " << usc::one_line(e.what()) << " (see usc --help)\n";
    return 2;
  } catch (const usc::cli::ExitCode& e) {
    return e.code;
  } catch (const usc::InputError& e) {
    // The flag that carries each kind of input: lower layers name the thing, the command line the flag.
    // A message that begins with the input's name ("steps: must be >= 1", "run DIR: ...", "cpus_per_task: ...")
    // gets the option in its place ("--steps: ...", "--run DIR: ...", "--cpus-per-task: ..."); an env error
    // that does not ("unknown env id ...") gets "--env: " in front.
    std::string msg = e.what();
    const std::string& kind = e.kind();
    if (msg.size() > kind.size() && msg.compare(0, kind.size(), kind) == 0 &&
        (msg[kind.size()] == ':' || msg[kind.size()] == ' ')) {
      std::string flag = kind;
      for (char& c : flag) if (c == '_') c = '-';
      msg = "--" + flag + msg.substr(kind.size());
    } else if (kind == "env") {
      msg = "--env: " + msg;
    }
    std::cerr << "usc: error: " << msg << "\n";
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
