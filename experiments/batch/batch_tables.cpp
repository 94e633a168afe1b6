#include "experiments/batch/batch_tables.hpp"

#include <cstdio>

namespace octamp::experiments {

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

const std::vector<std::string>& problems_header() {
  static const std::vector<std::string> h{"run",     "problem",   "seed",     "initial_state",  "plan_length", "actions",
                                          "new_acs", "acs_total", "demonstrations", "failures", "replans",     "solved",
                                          "plan_ms", "sim_s",     "wall_s",   "end",
                                          "disturbance", "disturbed", "moved_mm"};
  return h;
}

const std::vector<std::string>& actions_header() {
  static const std::vector<std::string> h{"run",     "problem", "plan",     "step",         "action",   "key",
                                          "demonstrated", "outcome", "cause", "query_ms", "traversal_ms",
                                          "trajectory_ms", "sim_s", "wall_s"};
  return h;
}

const std::vector<std::string>& plans_header() {
  static const std::vector<std::string> h{"run", "problem", "plan", "length", "solved", "plan_ms"};
  return h;
}

ProblemRow problem_row(int run, int problem, const execution::ProblemReport& r) {
  ProblemRow row;
  row.run = run;
  row.problem = problem;
  row.seed = r.seed;
  for (const auto& a : r.initial_state) row.initial_state += (row.initial_state.empty() ? "" : " ") + a;
  row.plan_length = r.plan_length;
  row.actions = static_cast<int>(r.actions.size());
  row.new_acs = r.new_acs;
  row.acs_total = r.acs_total;
  row.demonstrations = r.demonstrations;
  row.failures = r.failures;
  row.replans = r.replans;
  row.solved = r.solved;
  row.plan_ms = r.plan_ms;
  row.sim_s = r.sim_seconds;
  row.wall_s = r.wall_seconds;
  row.end = r.end;
  // a disturbed batch gives each problem one disturbance at most
  if (!r.disturbances.empty()) {
    row.disturbance = r.disturbances.front().spec;
    row.disturbed = r.disturbances.front().happened;
    row.moved_mm = r.disturbances.front().moved_m < 0.0 ? -1.0 : r.disturbances.front().moved_m * 1000.0;
  }
  return row;
}

std::string to_csv(const ProblemRow& r) {
  return csv_row({std::to_string(r.run), std::to_string(r.problem), std::to_string(r.seed), r.initial_state,
                  std::to_string(r.plan_length), std::to_string(r.actions), std::to_string(r.new_acs),
                  std::to_string(r.acs_total), std::to_string(r.demonstrations), std::to_string(r.failures),
                  std::to_string(r.replans), r.solved ? "1" : "0", fixed(r.plan_ms, 3), fixed(r.sim_s, 3),
                  fixed(r.wall_s, 3), r.end, r.disturbance, r.disturbed ? "1" : "0",
                  r.moved_mm < 0.0 ? "" : fixed(r.moved_mm, 1)});
}

std::string action_rows(int run, int problem, const execution::ProblemReport& r) {
  std::string out;
  for (const auto& a : r.actions)
    out += csv_row({std::to_string(run), std::to_string(problem), std::to_string(a.plan), std::to_string(a.step), a.action,
                    a.key, a.demonstrated ? "1" : "0", a.ok ? "ok" : "failed", a.cause, fixed(a.timings.query_ms, 4),
                    fixed(a.timings.traversal_ms, 4), fixed(a.timings.trajectory_ms, 4), fixed(a.sim_seconds, 3),
                    fixed(a.wall_seconds, 3)});
  return out;
}

std::string plan_rows(int run, int problem, const execution::ProblemReport& r) {
  std::string out;
  for (std::size_t i = 0; i < r.plans.size(); ++i)
    out += csv_row({std::to_string(run), std::to_string(problem), std::to_string(i), std::to_string(r.plans[i].length),
                    r.plans[i].solved ? "1" : "0", fixed(r.plans[i].milliseconds, 4)});
  return out;
}

std::vector<ProblemRow> read_problem_rows(const CsvTable& t) {
  const auto c = [&](const char* name) { return t.column(name); };
  const std::size_t run = c("run"), problem = c("problem"), seed = c("seed"), init = c("initial_state"),
                    length = c("plan_length"), actions = c("actions"), new_acs = c("new_acs"), acs = c("acs_total"),
                    demos = c("demonstrations"), failures = c("failures"), replans = c("replans"), solved = c("solved"),
                    plan_ms = c("plan_ms"), sim = c("sim_s"), wall = c("wall_s"), end = c("end");
  // a table written before disturbances were recorded reads as undisturbed
  const auto disturbance = t.find_column("disturbance"), disturbed = t.find_column("disturbed"), moved = t.find_column("moved_mm");
  std::vector<ProblemRow> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    ProblemRow r;
    r.run = static_cast<int>(t.integer(i, run));
    r.problem = static_cast<int>(t.integer(i, problem));
    r.seed = static_cast<std::uint64_t>(t.integer(i, seed));
    r.initial_state = t.rows[i][init];
    r.plan_length = static_cast<int>(t.integer(i, length));
    r.actions = static_cast<int>(t.integer(i, actions));
    r.new_acs = t.integer(i, new_acs);
    r.acs_total = t.integer(i, acs);
    r.demonstrations = static_cast<int>(t.integer(i, demos));
    r.failures = static_cast<int>(t.integer(i, failures));
    r.replans = static_cast<int>(t.integer(i, replans));
    r.solved = t.integer(i, solved) != 0;
    r.plan_ms = t.number(i, plan_ms);
    r.sim_s = t.number(i, sim);
    r.wall_s = t.number(i, wall);
    r.end = t.rows[i][end];
    if (disturbance) r.disturbance = t.rows[i][*disturbance];
    if (disturbed) r.disturbed = t.integer(i, *disturbed) != 0;
    if (moved && !t.rows[i][*moved].empty()) r.moved_mm = t.number(i, *moved);
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace octamp::experiments
