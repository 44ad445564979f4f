// `usc table DIR|results.csv --kind table1|table2`: the paper's tables from a sweep's results.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "report/results_table.h"
#include "sweep/sweep_collect.h"
#include "sweep/sweep_plan.h"

namespace {
struct TableOpts {
  std::string source, kind = "table1", format = "md", out, reference;
  bool paper = false, ci = false;
  std::vector<std::string> oracle;
};

usc::cli::Registrar reg(75, [](CLI::App& app) {
  auto o = std::make_shared<TableOpts>();
  auto* c = app.add_subcommand("table", "Make the paper's Table 1 or Table 2 from a sweep's results");
  c->add_option("source", o->source, "Sweep folder (collected first) or a results.csv")->required();
  c->add_option("--kind", o->kind, "table1 (reward and cost per task) | table2 (cost-map errors)")
      ->check(CLI::IsMember({"table1", "table2"}));
  c->add_option("--format", o->format, "md | csv | latex (default md)")->check(CLI::IsMember({"md", "csv", "latex"}));
  c->add_flag("--paper", o->paper, "Print the paper's figures beside ours");
  c->add_option("--reference", o->reference, "omnisafe: the field's published off-policy rows beside ours")
      ->check(CLI::IsMember({"omnisafe"}));
  c->add_flag("--ci", o->ci, "Add the 95 % bootstrap interval over seeds to every figure of ours");
  c->add_option("--oracle", o->oracle, "CSV files of usc eval --agent oracle --csv: a not-a-learner column (table1)");
  c->add_option("--out", o->out, "Write to this file instead of standard output");
  c->callback([o] {
    std::string csv = o->source;
    if (std::filesystem::is_directory(o->source)) {
      const usc::SweepManifest m = usc::read_manifest(o->source);
      csv = usc::collect_sweep(o->source, m).csv;
    } else if (!std::filesystem::exists(o->source)) {
      throw usc::UscError(o->source + ": no such sweep folder or results.csv");
    }
    usc::TableOptions t;
    t.kind = o->kind;
    t.format = o->format;
    t.paper = o->paper;
    t.reference = o->reference;
    t.ci = o->ci;
    for (const auto& f : o->oracle) {
      if (!std::filesystem::exists(f)) throw usc::UscError("--oracle: " + f + ": no such file");
      for (auto& r : usc::read_csv_rows(f)) t.oracle.push_back(std::move(r));
    }
    const std::string text = usc::make_table(usc::read_csv_rows(csv), t, csv);
    if (o->out.empty()) std::printf("%s", text.c_str());
    else {
      usc::write_file_atomic(o->out, text);
      std::printf("wrote %s\n", o->out.c_str());
    }
  });
});
}  // namespace
