#pragma once
// Keyings against each other on the same problems (paper Table III, SA against AC, one row per
// keying): total demonstrations, total failures, the share of problems executed without any
// failure, next to the paper's figures, and a table of what physically caused the failures.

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

/// One keying's batch in a comparison.
struct ComparedMode {
  std::string mode;  ///< the keying's name (sa, ac, ac-operators, …)
  BatchSummary summary;
  std::vector<FailedAction> failures;
};

/// The compared keyings' summaries and failures, in the order they are shown.
struct Comparison {
  std::vector<ComparedMode> modes;
};

/// How a keying is named in the tables: "SA" and "AC" as the paper names its two, the others by
/// their own name; a folder "<mode>-paper-loop" as "<name>, paper's loop".
[[nodiscard]] std::string mode_title(const std::string& mode);

/// Table III as Markdown, one row per keying, the paper's SA and AC rows after octamp's.
[[nodiscard]] std::string table3_markdown(const Comparison& c);
/// Table III as CSV: mode, source, problems, demonstrations, failures, without_failure, percent,
/// solved, sequences, the spread over sequences, and the action contexts stored at the end (mean
/// over sequences).
[[nodiscard]] std::string table3_csv(const Comparison& c);
/// The causes, counted per keying (one column each), most frequent first, as Markdown and CSV.
[[nodiscard]] std::string causes_markdown(const Comparison& c);
[[nodiscard]] std::string causes_csv(const Comparison& c);

}  // namespace octamp::experiments
