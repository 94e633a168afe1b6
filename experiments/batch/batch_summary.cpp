#include "experiments/batch/batch_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "experiments/batch/batch_config_json.hpp"
#include "experiments/batch/sample_statistics.hpp"

namespace octamp::experiments {

PaperValues paper_values(const std::string& task) {
  // Sec. IV: about 48 stacking and 66 pouring action contexts after 50 problems; a
  // demonstration is asked for in fewer than 10 % of the actions after about 20 problems
  if (task == "stacking") return {48.0, 20};
  if (task == "pouring") return {66.0, 20};
  return {};
}

BatchSummary summarise(const std::vector<ProblemRow>& rows, int problems) {
  BatchSummary s;
  std::map<int, std::vector<double>> acs, ratio;
  std::map<int, RunTotals> runs;
  for (const auto& r : rows) {
    if (r.problem < 0 || r.problem >= problems) continue;
    // a problem whose physics blew up ran no plan to its end: it is not one without failure
    const bool diverged = r.end.rfind("diverged", 0) == 0;
    const int clean = r.failures == 0 && !diverged ? 1 : 0;
    RunTotals& run = runs[r.run];
    run.run = r.run;
    ++run.problems;
    run.clean += clean;
    run.failures += r.failures;
    run.demonstrations += r.demonstrations;
    ++s.problems;
    s.solved += r.solved ? 1 : 0;
    s.diverged += diverged ? 1 : 0;
    s.clean += clean;
    s.failures += r.failures;
    s.demonstrations += r.demonstrations;
    s.actions += r.actions;
    s.replans += r.replans;
    s.sim_seconds += r.sim_s;
    s.wall_seconds += r.wall_s;
    acs[r.problem].push_back(static_cast<double>(r.acs_total));
    // a problem that executed no action (diverged, no plan, goal already held) asked for no
    // demonstration in no action: that is no ratio, not a ratio of 0
    if (r.actions > 0) ratio[r.problem].push_back(static_cast<double>(r.demonstrations) / r.actions);
    else ++s.without_actions;
  }
  for (const auto& [p, values] : acs) {
    IndexStats st;
    st.problem = p;
    st.runs = static_cast<int>(values.size());
    const MeanStd acs_stats = mean_std(values), ratio_stats = mean_std(ratio[p]);
    st.acs_mean = acs_stats.mean;
    st.acs_std = acs_stats.sd;
    st.ratio_runs = static_cast<int>(ratio[p].size());
    st.demo_ratio_mean = ratio_stats.mean;
    st.demo_ratio_std = ratio_stats.sd;
    s.per_problem.push_back(st);
  }
  for (const auto& [index, run] : runs) s.per_run.push_back(run);
  for (std::size_t i = s.per_problem.size(); i-- > 0;) {
    if (s.per_problem[i].ratio_runs == 0) continue;
    if (s.per_problem[i].demo_ratio_mean >= 0.10) break;
    s.ratio_below_10_from = s.per_problem[i].problem + 1;
  }
  return s;
}

std::string per_problem_csv(const BatchSummary& s) {
  std::string out = "problem,runs,acs_mean,acs_std,demo_ratio_mean,demo_ratio_std\n";
  for (const auto& p : s.per_problem)
    out += std::to_string(p.problem + 1) + "," + std::to_string(p.runs) + "," + fixed(p.acs_mean, 4) + "," +
           fixed(p.acs_std, 4) + "," + (p.ratio_runs > 0 ? fixed(p.demo_ratio_mean, 5) : "") + "," +
           (p.ratio_runs > 0 ? fixed(p.demo_ratio_std, 5) : "") + "\n";
  return out;
}

std::string summary_json(const BatchConfig& c, const BatchSummary& s, double elapsed, int jobs) {
  // rounded as the tables are: the summary of the same batch is the same text
  const auto rounded = [](double v, int places) { return std::stod(fixed(v, places)); };
  nlohmann::ordered_json o;
  o["config"] = config_object(c);
  o["totals"] = {{"problems", s.problems},
                 {"solved", s.solved},
                 {"without_failure", s.clean},
                 {"failures", s.failures},
                 {"diverged", s.diverged},
                 {"demonstrations", s.demonstrations},
                 {"actions", s.actions},
                 {"replans", s.replans},
                 {"sim_seconds", rounded(s.sim_seconds, 3)},
                 {"problem_wall_seconds", rounded(s.wall_seconds, 3)}};
  o["demo_ratio_below_10_percent_from_problem"] = s.ratio_below_10_from;
  o["elapsed_seconds"] = rounded(elapsed, 3);
  o["jobs"] = jobs;
  o["per_problem"] = nlohmann::ordered_json::array();
  for (const auto& p : s.per_problem)
    o["per_problem"].push_back({{"problem", p.problem + 1},
                                {"runs", p.runs},
                                {"acs_mean", rounded(p.acs_mean, 4)},
                                {"acs_std", rounded(p.acs_std, 4)},
                                // an index where no run had an action has no ratio
                                {"demo_ratio_mean", p.ratio_runs > 0 ? nlohmann::ordered_json(rounded(p.demo_ratio_mean, 5)) : nullptr},
                                {"demo_ratio_std", p.ratio_runs > 0 ? nlohmann::ordered_json(rounded(p.demo_ratio_std, 5)) : nullptr}});
  return o.dump(2) + "\n";
}

std::string duration_text(double seconds) {
  if (seconds < 60.0) return fixed(seconds, 1) + " s";
  const long total = std::lround(seconds);
  if (total < 3600) return std::to_string(total / 60) + " min " + std::to_string(total % 60) + " s";
  return std::to_string(total / 3600) + " h " + std::to_string((total % 3600) / 60) + " min";
}

std::string summary_text(const BatchConfig& c, const BatchSummary& s, double elapsed, int jobs) {
  const PaperValues paper = paper_values(c.task);
  std::string t = c.task + " (" + c.mode + "), " + std::to_string(c.runs) + (c.runs == 1 ? " run × " : " runs × ") +
                  std::to_string(c.problems) + (c.problems == 1 ? " problem: " : " problems: ") + std::to_string(s.solved) + "/" + std::to_string(s.problems) + " solved, " +
                  std::to_string(s.failures) + " failures (" + std::to_string(s.clean) + " problems without failure), " +
                  std::to_string(s.demonstrations) + " demonstrations in " + std::to_string(s.actions) + " actions";
  if (s.diverged > 0)
    t += ", " + std::to_string(s.diverged) + (s.diverged == 1 ? " problem" : " problems") +
         " diverged (problems.csv's end column has MuJoCo's warning)";
  if (!s.per_problem.empty()) {
    const auto& last = s.per_problem.back();
    t += ", ACs after " + std::to_string(last.problem + 1) + " problems " + fixed(last.acs_mean, 1) + " ± " +
         fixed(last.acs_std, 1);
    if (paper.acs_after_50 > 0) t += " (paper ≈ " + fixed(paper.acs_after_50, 0) + " after 50)";
    const bool any_ratio = std::any_of(s.per_problem.begin(), s.per_problem.end(),
                                       [](const IndexStats& p) { return p.ratio_runs > 0; });
    if (any_ratio) {
      t += s.ratio_below_10_from > 0 ? ", demo ratio < 10 % from problem " + std::to_string(s.ratio_below_10_from)
                                     : ", demo ratio never stays below 10 %";
      if (paper.ratio_below_10_after > 0) t += " (paper: after " + std::to_string(paper.ratio_below_10_after) + ")";
    }
    if (s.without_actions > 0)
      t += ", " + std::to_string(s.without_actions) + (s.without_actions == 1 ? " problem" : " problems") +
           " with no action left out of the demo ratio";
  }
  t += ", " + duration_text(elapsed) + " on " + std::to_string(jobs) + (jobs == 1 ? " core" : " cores");
  return t;
}

}  // namespace octamp::experiments
