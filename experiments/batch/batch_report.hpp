#pragma once
// `octamp report`: one static HTML page for a batch or comparison folder — the summary, Table
// III, the figures, the problems, and for every problem with a failure its contact sheet and a
// video of each failed action with the cause under it. No server, no script beyond sorting a
// table; it opens from the file system. This part only writes the page from the tables and the
// media the replays made (failure_replay.hpp).

#include <cstdint>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

namespace octamp::experiments {

/// A failed action as actions.csv records it, with where it stood in the problem (plan, step).
struct FailedStep {
  int plan = 0;
  int step = 0;
  std::string action;
  std::string cause;
};

/// One executed action as actions.csv records it: (plan, step, action, outcome, cause).
using RecordedAction = std::tuple<int, int, std::string, std::string, std::string>;

/// A problem of a batch with at least one failed action.
struct FailedProblem {
  int run = 0;
  int problem = 0;
  std::uint64_t seed = 0;
  std::vector<FailedStep> failures;
  std::vector<RecordedAction> recorded;  ///< every action of the problem, what a replay must repeat
};

/// The problems of a finished batch folder that had a failure, in run and problem order.
/// @throws CsvError when actions.csv or problems.csv does not parse.
[[nodiscard]] std::vector<FailedProblem> failed_problems(const std::filesystem::path& batch_dir);

/// A failure as the page shows it: the problem, and what its replay made (paths relative to
/// the page's folder; empty when none).
struct ReportedFailure {
  std::string batch;  ///< the batch's label (its mode)
  FailedProblem problem;
  std::string contact_sheet;
  std::vector<std::string> videos;   ///< per problem.failures entry
  std::vector<std::string> posters;  ///< per entry: the clip's last frame
  bool replayed = false;            ///< a replay ran to its end
  bool reproduced = false;          ///< and its actions were the batch's
  std::string note;                 ///< how the database was had, how the replay differed, or why none ran
};

/// A batch on the page: its label and folder.
struct ReportBatch {
  std::string label;
  std::filesystem::path dir;
};

/// What the page is made of. Figure and table paths are relative to the page's folder.
struct ReportPage {
  std::string title;
  std::vector<ReportBatch> batches;
  std::vector<std::string> figures;   ///< PNGs, in order
  std::filesystem::path table3_csv;   ///< empty for a single batch
  std::filesystem::path causes_csv;   ///< empty for a single batch
  std::filesystem::path disturbances_csv;  ///< an `octamp disturb` folder's table, else empty
  std::vector<ReportedFailure> failures;
};

/// The page. @throws CsvError for a table that does not parse.
[[nodiscard]] std::string report_html(const ReportPage& page);

/// `text` with &, <, >, " escaped for HTML.
[[nodiscard]] std::string html_escape(const std::string& text);

}  // namespace octamp::experiments
