// Scenario files -> validated Scenario values: the input guards, YAML's own errors as located
// messages, and file reading. The schema is parsed in scenario_parse.cpp.
#include "scenarios/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <fstream>

#include "common/error.h"
#include "scenarios/scenario_parse.h"
#include "scenarios/yaml_reader.h"

namespace usc {

Scenario parse_scenario(const std::string& text, const std::string& label) {
  try {
    yaml::guard_input(text, label, kMaxScenarioBytes, kMaxScenarioDepth);
    yaml::guard_events(text, label, kMaxScenarioEvents);  // one document, bounded; see yaml_reader.h
    const YAML::Node doc = YAML::Load(text);
    if (doc.IsNull()) throw UscError(located(label, 1, 1, "", "the file is empty (valid: a mapping with at least 'objects')"));
    YAML::Mark start;  // line 0, column 0 -> printed as 1:1
    const yaml::Value root(&label, doc, "", start);
    if (!doc.IsMap()) root.fail("expected a mapping of keys (name, task, placement, agent, objects, ...), got " + root.describe());
    return scenario_detail::parse_root(root, label);
  } catch (const UscError&) {
    throw;
  } catch (const YAML::Exception& e) {
    const bool known = !e.mark.is_null();
    throw UscError(located(label, known ? e.mark.line + 1 : 0, known ? e.mark.column + 1 : 0, "",
                           "invalid YAML: " + e.msg));
  } catch (const std::exception& e) {
    throw UscError(located(label, 0, 0, "", std::string("cannot parse: ") + e.what()));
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
