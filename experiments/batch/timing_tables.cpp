#include "experiments/batch/timing_tables.hpp"

#include <algorithm>
#include <map>

#include "experiments/batch/batch_tables.hpp"

namespace octamp::experiments {

std::vector<PlanTiming> plan_timings(const std::string& task, const CsvTable& t) {
  const std::size_t length = t.column("length"), solved = t.column("solved"), ms = t.column("plan_ms");
  std::vector<PlanTiming> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.integer(i, solved) != 0) out.push_back({task, static_cast<int>(t.integer(i, length)), t.number(i, ms)});
  return out;
}

std::string plan_timings_csv(const std::vector<PlanTiming>& plans) {
  std::string out = "task,length,plan_ms\n";
  for (const auto& p : plans) out += p.task + "," + std::to_string(p.length) + "," + fixed(p.milliseconds, 4) + "\n";
  return out;
}

std::string planning_table_markdown(const std::vector<PlanTiming>& plans) {
  std::map<std::pair<std::string, int>, std::vector<double>> by;
  for (const auto& p : plans) by[{p.task, p.length}].push_back(p.milliseconds);
  std::string t = "| task | plan length | plans | median ms | max ms |\n|---|---|---|---|---|\n";
  for (auto& [k, v] : by) {
    std::sort(v.begin(), v.end());
    const double median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    t += "| " + k.first + " | " + std::to_string(k.second) + " | " + std::to_string(v.size()) + " | " + fixed(median, 3) +
         " | " + fixed(v.back(), 3) + " |\n";
  }
  return t;
}

GroundingRow grounding_timings(const std::string& task, const CsvTable& t) {
  const std::size_t demonstrated = t.column("demonstrated"), q = t.column("query_ms"), tr = t.column("traversal_ms"),
                    tj = t.column("trajectory_ms");
  std::vector<double> qs, trs, tjs;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.rows[i][demonstrated] == "1") continue;
    qs.push_back(t.number(i, q));
    trs.push_back(t.number(i, tr));
    tjs.push_back(t.number(i, tj));
  }
  GroundingRow r;
  r.task = task;
  r.acs = static_cast<int>(qs.size());
  r.query_ms = mean_std(qs);
  r.traversal_ms = mean_std(trs);
  r.trajectory_ms = mean_std(tjs);
  return r;
}

std::string grounding_table_markdown(const std::vector<GroundingRow>& rows) {
  std::string t = "| task | stored schemata executed | query ms | traversal ms | trajectory ms |\n|---|---|---|---|---|\n";
  auto ms = [](const MeanStd& v) { return fixed(v.mean, 3) + " ± " + fixed(v.sd, 3); };
  for (const auto& r : rows)
    t += "| " + r.task + " | " + std::to_string(r.acs) + " | " + ms(r.query_ms) + " | " + ms(r.traversal_ms) + " | " +
         ms(r.trajectory_ms) + " |\n";
  t += "| paper (Sec. IV) | | 5.7 | 10 | 10.6 |\n";
  return t;
}

}  // namespace octamp::experiments
