// Scenario files -> validated Scenario values: the input guards, YAML's own errors as located
// messages, and file reading. The schema is parsed in scenario_parse.cpp.
#include "scenarios/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <fstream>

#include "common/error.h"
#include "common/yaml/yaml_reader.h"
#include "scenarios/scenario_parse.h"

namespace usc {

Scenario parse_scenario(const std::string& text, const std::string& label) {
  yaml::Errors errors(yaml::Errors::Mode::FirstThrows);  // a scenario stops at its first problem
  yaml::Document doc(label, errors);
  try {
    yaml::guard_input(text, label, kMaxScenarioBytes, kMaxScenarioDepth, "scenario");
    yaml::guard_events(text, label, kMaxScenarioEvents, "scenario");  // one document, bounded; see yaml_reader.h
    doc.parse(text, "invalid YAML: ");
    const yaml::Value root = doc.root();
    if (root.is_null()) root.fail("the file is empty (valid: a mapping with at least 'objects')");
    if (!root.node().IsMap())
      root.fail("expected a mapping of keys (name, task, placement, agent, objects, ...), got " + root.describe());
    return scenario_detail::parse_root(root, label);
  } catch (const UscError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw UscError(doc.located(e.mark, "", "invalid YAML: " + e.msg));
  } catch (const std::exception& e) {
    throw UscError(doc.located(YAML::Mark::null_mark(), "", std::string("cannot parse: ") + e.what()));
  }
}

Scenario load_scenario_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UscError(path + ": cannot open scenario file");
  std::string text;
  char buf[65536];
  while (in) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxScenarioBytes)
      throw UscError(located(path, 0, 0, "", "file is larger than the " + std::to_string(kMaxScenarioBytes) +
                                                 " bytes a scenario may have"));
  }
  if (in.bad()) throw UscError(path + ": cannot read scenario file (is it a directory?)");
  return parse_scenario(text, path);
}

}  // namespace usc
