#pragma once
// Fig. 7 and the grounding timings from batch outputs: planning time against plan length for
// every planner call, and per stored-schema execution the time of the database query, the
// schema traversal and the trajectory generation (paper Sec. IV: 5.7 / 10 / 10.6 ms).

#include <string>
#include <vector>

#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/sample_statistics.hpp"

namespace octamp::experiments {

/// One planner call of a batch.
struct PlanTiming {
  std::string task;
  int length = 0;
  double milliseconds = 0.0;
};

/// Planner calls that found a plan, from a batch's plans.csv.
[[nodiscard]] std::vector<PlanTiming> plan_timings(const std::string& task, const CsvTable& plans);

/// fig7_plans.csv: task, length, plan_ms (every plan, for the scatter).
[[nodiscard]] std::string plan_timings_csv(const std::vector<PlanTiming>& plans);

/// Per task and plan length: plans, median and largest time, as Markdown.
[[nodiscard]] std::string planning_table_markdown(const std::vector<PlanTiming>& plans);

/// Mean ± standard deviation of the grounding timings per AC, one row per task.
struct GroundingRow {
  std::string task;
  int acs = 0;  ///< stored schemata executed (demonstrated actions have no grounding)
  MeanStd query_ms, traversal_ms, trajectory_ms;
};
[[nodiscard]] GroundingRow grounding_timings(const std::string& task, const CsvTable& actions);
[[nodiscard]] std::string grounding_table_markdown(const std::vector<GroundingRow>& rows);

}  // namespace octamp::experiments
