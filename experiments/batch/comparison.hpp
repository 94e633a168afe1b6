#pragma once
// SA against AC on the same problems (paper Table III): total demonstrations, total failures,
// the share of problems executed without any failure, next to the paper's figures, and a table
// of what physically caused the failures.

#include <string>
#include <vector>

#include "experiments/batch/batch_summary.hpp"
#include "experiments/batch/csv_table.hpp"

namespace octamp::experiments {

/// One executed action that failed, as read from actions.csv.
struct FailedAction {
  std::string action;
  std::string cause;
  bool demonstrated = false;
};

/// Failed actions of an actions.csv table.
[[nodiscard]] std::vector<FailedAction> failed_actions(const CsvTable& actions);

/// A failure's cause reduced to what it was physically, for counting: the operator, then the
/// physical account with figures and parenthesised details dropped ("place-side: the robot
/// struck redc; redc was knocked over"), or the controller's verdict when the physics showed
/// nothing ("place-top, stored motion: end pose not reachable"; "... , teacher: lower: blocked").
[[nodiscard]] std::string cause_category(const FailedAction& failure);

/// Both modes' summaries and failures.
struct Comparison {
  BatchSummary sa;
  BatchSummary ac;
  std::vector<FailedAction> sa_failures;
  std::vector<FailedAction> ac_failures;
};

/// Table III as Markdown, octamp's rows next to the paper's.
[[nodiscard]] std::string table3_markdown(const Comparison& c);
/// Table III as CSV: mode, source, problems, demonstrations, failures, without_failure, percent, solved.
[[nodiscard]] std::string table3_csv(const Comparison& c);
/// The causes, counted per mode, most frequent first, as Markdown and CSV.
[[nodiscard]] std::string causes_markdown(const Comparison& c);
[[nodiscard]] std::string causes_csv(const Comparison& c);

}  // namespace octamp::experiments
