#pragma once
// The paper's reported figures (Bethell et al., "Safe But Not Sorry", Tables 1 and 2), as data:
// the one place they are written down in the project (`usc table --paper` prints them beside ours).
#include <optional>
#include <string>

namespace usc {

struct PaperValue {
  double mean = 0.0, std = 0.0;
};

// Table 1: per task (our env id) and agent, episodic reward or cost ("reward" | "cost").
std::optional<PaperValue> paper_table1(const std::string& env_id, const std::string& agent, const std::string& what);
// Table 2 (CarGoal2): per agent (sc, csc, usc) and metric (gradient_mse, contrast_error, entropy_error).
std::optional<PaperValue> paper_table2(const std::string& agent, const std::string& metric);
// The paper's name and cost limit for one of our env ids ("" when the paper has no such task).
std::string paper_task_name(const std::string& env_id);

}  // namespace usc
