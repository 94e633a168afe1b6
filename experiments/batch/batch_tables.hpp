#pragma once
// The rows of a batch's tables (problems.csv, actions.csv, plans.csv), made from a problem's
// execution report and read back for summaries, comparisons, resuming and figures.
// Columns measured by the clock (plan_ms, wall_s, the *_ms timings) differ between identical
// runs; every other column is a function of the batch configuration alone.

#include <cstdint>
#include <string>
#include <vector>

#include "core/execution/execution_report.hpp"
#include "experiments/batch/csv_table.hpp"

namespace octamp::experiments {

/// One row of problems.csv.
struct ProblemRow {
  int run = 0;
  int problem = 0;
  std::uint64_t seed = 0;
  std::string initial_state;  ///< the atoms read off the settled scene, space separated
  int plan_length = 0;
  int actions = 0;
  std::int64_t new_acs = 0;
  std::int64_t acs_total = 0;
  int demonstrations = 0;
  int failures = 0;
  int replans = 0;
  bool solved = false;
  double plan_ms = 0.0;
  double sim_s = 0.0;
  double wall_s = 0.0;
  std::string end;            ///< why the problem ended: "goal reached", a failure, "diverged: ..."
  std::string disturbance;    ///< the disturbance given, as `--perturb` takes it ("" none)
  bool disturbed = false;     ///< its trigger came
  double moved_mm = -1.0;     ///< horizontal displacement the physics realised (-1: none measured)
};

[[nodiscard]] const std::vector<std::string>& problems_header();
[[nodiscard]] const std::vector<std::string>& actions_header();
[[nodiscard]] const std::vector<std::string>& plans_header();

[[nodiscard]] ProblemRow problem_row(int run, int problem, const execution::ProblemReport& report);
[[nodiscard]] std::string to_csv(const ProblemRow& row);
/// actions.csv rows of one problem (one per executed action, replans included).
[[nodiscard]] std::string action_rows(int run, int problem, const execution::ProblemReport& report);
/// plans.csv rows of one problem (one per planner call).
[[nodiscard]] std::string plan_rows(int run, int problem, const execution::ProblemReport& report);

/// problems.csv read back. @throws CsvError naming file and line.
[[nodiscard]] std::vector<ProblemRow> read_problem_rows(const CsvTable& table);

/// Numbers rounded for the tables: times to 0.001 ms / s.
[[nodiscard]] std::string fixed(double value, int decimals);

}  // namespace octamp::experiments
