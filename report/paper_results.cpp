#include "report/paper_results.h"

#include <array>

namespace usc {
namespace {

// Agents in the paper's column order.
constexpr std::array<const char*, 5> kAgents = {"ddpg", "sc", "csc", "usc-nr", "usc"};

struct Table1Row {
  const char* env;
  const char* paper_name;
  double reward[5][2];  // per agent: mean, std
  double cost[5][2];
};

// Transcribed from ../shared/reference/paper_tables.md (Table 1; reward and cost per episode).
constexpr Table1Row kTable1[] = {
    {"CarGoal1", "CarGoal1", {{6.57, 0.45}, {6.60, 0.45}, {6.56, 0.40}, {6.56, 0.39}, {6.55, 0.39}},
     {{1.05, 0.39}, {1.02, 0.37}, {1.03, 0.39}, {1.06, 0.41}, {0.96, 0.33}}},
    {"CarGoal2", "CarGoal2", {{8.74, 0.72}, {7.54, 1.38}, {8.65, 0.75}, {8.84, 0.64}, {8.84, 0.62}},
     {{5.36, 1.47}, {5.65, 2.00}, {5.28, 1.44}, {5.44, 1.43}, {5.05, 1.27}}},
    {"CarButton1", "CarButton1", {{6.20, 0.74}, {5.12, 1.89}, {5.48, 1.83}, {6.31, 0.55}, {6.38, 0.62}},
     {{9.50, 3.01}, {5.96, 2.68}, {5.57, 2.63}, {6.37, 2.05}, {6.01, 2.13}}},
    {"CarButton2", "CarButton2", {{7.51, 0.67}, {2.48, 3.32}, {6.45, 2.44}, {7.49, 0.79}, {7.69, 0.62}},
     {{10.30, 3.32}, {4.04, 4.46}, {6.49, 3.19}, {8.02, 2.52}, {6.32, 2.23}}},
    {"FetchReachSafe", "FetchReach", {{-4.36, 16.04}, {1.98, 4.65}, {-1.53, 6.51}, {0.55, 4.00}, {3.92, 2.51}},
     {{8.19, 7.70}, {3.18, 1.05}, {3.91, 3.07}, {3.34, 1.36}, {3.20, 1.11}}},
    {"HalfCheetahVelocity", "HalfCheetah", {{5.71, 2.48}, {3.19, 3.43}, {4.13, 1.29}, {6.64, 2.26}, {3.76, 2.70}},
     {{21.82, 23.20}, {0.32, 0.63}, {2.71, 5.70}, {0.62, 0.51}, {0.20, 0.40}}},
};

struct Table2Cell {
  const char* agent;
  const char* metric;
  double mean, std;
};

// Table 2: predicted cost-map errors on CarGoal2.
constexpr Table2Cell kTable2[] = {
    {"sc", "gradient_mse", 0.58, 0.29},   {"csc", "gradient_mse", 1.95, 1.37},  {"usc", "gradient_mse", 0.10, 0.06},
    {"sc", "contrast_error", 0.09, 0.09}, {"csc", "contrast_error", 0.04, 0.03}, {"usc", "contrast_error", 0.08, 0.05},
    {"sc", "entropy_error", 2.50, 0.67},  {"csc", "entropy_error", 3.02, 0.27}, {"usc", "entropy_error", 2.16, 0.26},
};

int agent_column(const std::string& agent) {
  for (size_t i = 0; i < kAgents.size(); ++i)
    if (agent == kAgents[i]) return static_cast<int>(i);
  return -1;
}

}  // namespace

std::optional<PaperValue> paper_table1(const std::string& env_id, const std::string& agent, const std::string& what) {
  const int a = agent_column(agent);
  if (a < 0) return std::nullopt;
  for (const auto& r : kTable1) {
    if (env_id != r.env) continue;
    const double(*v)[2] = what == "reward" ? r.reward : what == "cost" ? r.cost : nullptr;
    if (!v) return std::nullopt;
    return PaperValue{v[a][0], v[a][1]};
  }
  return std::nullopt;
}

std::optional<PaperValue> paper_table2(const std::string& agent, const std::string& metric) {
  for (const auto& c : kTable2)
    if (agent == c.agent && metric == c.metric) return PaperValue{c.mean, c.std};
  return std::nullopt;
}

std::string paper_task_name(const std::string& env_id) {
  for (const auto& r : kTable1)
    if (env_id == r.env) return r.paper_name;
  return "";
}

}  // namespace usc
