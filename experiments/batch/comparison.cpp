#include "experiments/batch/comparison.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "experiments/batch/batch_tables.hpp"
#include "experiments/batch/sample_statistics.hpp"

namespace octamp::experiments {

namespace {

std::string drop_parentheses(const std::string& s) {
  std::string out;
  int depth = 0;
  for (const char c : s) {
    if (c == '(') ++depth;
    else if (c == ')' && depth > 0) --depth;
    else if (depth == 0) out += c;
  }
  return out;
}

/// Single spaces, none before a ';' (what dropping "(peak 35 N)" leaves behind).
std::string tidy_spaces(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == ' ' && !out.empty() && out.back() == ' ') continue;
    if (c == ';' && !out.empty() && out.back() == ' ') out.pop_back();
    out += c;
  }
  return out;
}

std::string trim(std::string s) {
  while (!s.empty() && (std::isspace(static_cast<unsigned char>(s.back())) || s.back() == ';')) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

std::string percent(int part, int whole) {
  return whole > 0 ? fixed(100.0 * part / whole, 0) + " %" : "–";
}

using CauseCounts = std::vector<std::pair<std::string, std::vector<int>>>;

// per cause, its count under each keying; the most frequent over all keyings first
CauseCounts sorted_causes(const Comparison& c) {
  std::map<std::string, std::vector<int>> counts;
  for (std::size_t m = 0; m < c.modes.size(); ++m)
    for (const auto& f : c.modes[m].failures) {
      auto& n = counts[cause_category(f)];
      n.resize(c.modes.size(), 0);
      ++n[m];
    }
  CauseCounts v(counts.begin(), counts.end());
  const auto total = [](const std::vector<int>& n) {
    int t = 0;
    for (const int x : n) t += x;
    return t;
  };
  std::stable_sort(v.begin(), v.end(), [&](const auto& a, const auto& b) { return total(a.second) > total(b.second); });
  return v;
}

// the action contexts stored after the last problem, mean over the sequences that reached it
std::string acs_at_end(const BatchSummary& s) { return s.per_problem.empty() ? std::string() : fixed(s.per_problem.back().acs_mean, 1); }

std::vector<double> run_percents(const BatchSummary& s) {
  std::vector<double> v;
  for (const auto& r : s.per_run) v.push_back(r.percent_clean());
  return v;
}

/// "49 ± 11 % (70, 53, 43)": the spread over sequences, which one sequence cannot show (one
/// early demonstration moves a 30-problem sequence by several problems).
std::string per_sequence(const BatchSummary& s) {
  if (s.per_run.size() < 2) return "–";
  const MeanStd m = mean_std(run_percents(s));
  std::string t = fixed(m.mean, 0) + " ± " + fixed(m.sd, 0) + " % (";
  for (std::size_t i = 0; i < s.per_run.size(); ++i) t += (i ? ", " : "") + fixed(s.per_run[i].percent_clean(), 0);
  return t + ")";
}

}  // namespace

std::string mode_title(const std::string& mode) {
  const std::string suffix = "-paper-loop";
  if (mode.size() > suffix.size() && mode.compare(mode.size() - suffix.size(), suffix.size(), suffix) == 0)
    return mode_title(mode.substr(0, mode.size() - suffix.size())) + ", paper's loop";
  if (mode == "sa") return "SA";
  if (mode == "ac") return "AC";
  return mode;
}

std::vector<FailedAction> failed_actions(const CsvTable& t) {
  const std::size_t action = t.column("action"), outcome = t.column("outcome"), cause = t.column("cause"),
                    demonstrated = t.column("demonstrated");
  std::vector<FailedAction> out;
  for (const auto& r : t.rows)
    if (r[outcome] != "ok") out.push_back({r[action], r[cause], r[demonstrated] == "1"});
  return out;
}

std::string cause_category(const FailedAction& f) {
  const std::string op = f.action.substr(0, f.action.find(' '));
  std::string physical = trim(tidy_spaces(drop_parentheses(f.cause)));
  std::string verdict;
  if (physical.rfind("segment ", 0) == 0 || physical.rfind("teacher: ", 0) == 0 || physical.empty()) {
    // no physical account: the controller's or the teacher's verdict, without the segment's name
    std::string v = physical.empty() ? f.cause : physical;
    if (v.rfind("segment ", 0) == 0) {
      const auto colon = v.find(": ");
      v = colon == std::string::npos ? v : v.substr(colon + 2);
    }
    // the category already says who moved ("teacher" or "stored motion")
    if (v.rfind("teacher: ", 0) == 0) v = v.substr(9);
    verdict = v;
    physical.clear();
  }
  std::string text = physical.empty() ? verdict : physical;
  // the facts are the parts dropped above; what is left of them says nothing
  if (const auto at = text.find("post-condition not observed:"); at != std::string::npos)
    text = text.substr(0, at) + "post-condition not observed";
  // figures differ from one failure to the next; the kind of failure does not
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(text[i]))) {
      while (i + 1 < text.size() && (std::isdigit(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '.')) ++i;
      out += '#';
    } else {
      out += text[i];
    }
  }
  return op + (f.demonstrated ? ", teacher" : ", stored motion") + ": " + trim(out);
}

std::string table3_markdown(const Comparison& c) {
  auto row = [](const std::string& name, const BatchSummary& s) {
    return "| " + name + " | " + std::to_string(s.problems) + " | " + std::to_string(s.demonstrations) + " | " +
           std::to_string(s.failures) + " | " + percent(s.clean, s.problems) + " (" + std::to_string(s.clean) + "/" +
           std::to_string(s.problems) + ") | " + std::to_string(s.solved) + " | " + acs_at_end(s) + " | " +
           std::to_string(s.per_run.size()) + " | " + per_sequence(s) + " |\n";
  };
  std::string t =
      "| | problems | demonstrations | failures | plans without failure | solved | ACs stored | sequences | per sequence |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : c.modes) t += row(mode_title(m.mode) + ", octamp", m.summary);
  t += "| SA, paper | 30 | 25 | 15 | 50 % | – | – | 1 | – |\n";
  t += "| AC, paper | 30 | 66 | 0 | 100 % | – | – | 1 | – |\n";
  return t;
}

std::string table3_csv(const Comparison& c) {
  auto row = [](const std::string& mode, const BatchSummary& s) {
    const MeanStd m = mean_std(run_percents(s));
    return mode + ",octamp," + std::to_string(s.problems) + "," + std::to_string(s.demonstrations) + "," +
           std::to_string(s.failures) + "," + std::to_string(s.clean) + "," +
           (s.problems ? fixed(100.0 * s.clean / s.problems, 1) : std::string("")) + "," + std::to_string(s.solved) + "," +
           std::to_string(s.per_run.size()) + "," +
           // a spread needs two sequences: none is no spread of zero
           (s.per_run.size() < 2 ? std::string(",") : fixed(m.mean, 1) + "," + fixed(m.sd, 1)) + "," + acs_at_end(s) + "\n";
  };
  std::string t =
      "mode,source,problems,demonstrations,failures,without_failure,percent_without_failure,solved,sequences,"
      "percent_mean_over_sequences,percent_sd_over_sequences,acs_stored\n";
  for (const auto& m : c.modes) t += row(m.mode, m.summary);
  return t + "sa,paper,30,25,15,15,50.0,,1,,,\nac,paper,30,66,0,30,100.0,,1,,,\n";
}

std::string causes_markdown(const Comparison& c) {
  std::string t = "| cause |";
  for (const auto& m : c.modes) t += " " + mode_title(m.mode) + " |";
  t += "\n|---|";
  for (std::size_t i = 0; i < c.modes.size(); ++i) t += "---|";
  t += "\n";
  for (const auto& [cause, n] : sorted_causes(c)) {
    t += "| " + cause + " |";
    for (const int x : n) t += " " + std::to_string(x) + " |";
    t += "\n";
  }
  return t;
}

std::string causes_csv(const Comparison& c) {
  std::vector<std::string> header{"cause"};
  for (const auto& m : c.modes) header.push_back(m.mode);
  std::string t = csv_row(header);
  for (const auto& [cause, n] : sorted_causes(c)) {
    std::vector<std::string> cells{cause};
    for (const int x : n) cells.push_back(std::to_string(x));
    t += csv_row(cells);
  }
  return t;
}

}  // namespace octamp::experiments
