#include "experiments/batch/disturbance_tables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "experiments/batch/csv_table.hpp"

namespace octamp::experiments {

namespace {

std::string share(int part, int whole) {
  return whole > 0 ? std::to_string(part) + "/" + std::to_string(whole) + " (" + fixed(100.0 * part / whole, 0) + " %)" : "–";
}

std::string size_text(double m) { return fixed(m * 100.0, 1); }

// the column head for a mode's sizes: what was done, by how much
std::string kindOf(const std::vector<DisturbanceCell>& cells, const std::string& mode) {
  for (const auto& c : cells)
    if (c.mode == mode) return c.kind == "knock" ? "top knocked" : "slid";
  return "slid";
}

}  // namespace

const std::vector<DisturbanceHandling>& disturbance_handlings() {
  static const std::vector<DisturbanceHandling> all{{"none", "schema_start", false},
                                                    {"adapt", "continuous", false},
                                                    {"replan", "schema_start", true},
                                                    {"adapt+replan", "continuous", true},
                                                    {"segment", "segment_start", false},
                                                    {"segment+replan", "segment_start", true}};
  return all;
}

const DisturbanceHandling& disturbance_handling(const std::string& name) {
  std::string names;
  for (const auto& h : disturbance_handlings()) {
    if (h.name == name) return h;
    names += (names.empty() ? "" : ", ") + h.name;
  }
  throw std::invalid_argument("unknown handling '" + name + "'; known: " + names);
}

DisturbanceCell disturbance_cell(std::string mode, std::string handling, double size_m, const std::vector<ProblemRow>& problems,
                                 const std::vector<FailedAction>& failures) {
  DisturbanceCell c;
  c.mode = std::move(mode);
  c.handling = std::move(handling);
  c.size_m = size_m;
  double moved = 0.0, sim = 0.0;
  int measured = 0;
  for (const ProblemRow& r : problems) {
    // a diverged problem is no plan without failure (as in Table III)
    const bool clean = r.failures == 0 && r.end.rfind("diverged", 0) != 0;
    ++c.problems;
    c.solved += r.solved ? 1 : 0;
    c.clean += clean ? 1 : 0;
    c.failures += r.failures;
    c.replans += r.replans;
    sim += r.sim_s;
    if (!r.disturbed) continue;
    ++c.disturbed;
    c.disturbed_solved += r.solved ? 1 : 0;
    c.disturbed_clean += clean ? 1 : 0;
    if (r.moved_mm >= 0.0) {
      moved += r.moved_mm;
      ++measured;
    }
  }
  c.moved_mm_mean = measured > 0 ? moved / measured : -1.0;
  c.sim_s_mean = c.problems > 0 ? sim / c.problems : 0.0;
  std::map<std::string, int> counts;
  for (const auto& f : failures) ++counts[cause_category(f)];
  c.causes.assign(counts.begin(), counts.end());
  std::stable_sort(c.causes.begin(), c.causes.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return c;
}

void set_extra_time(std::vector<DisturbanceCell>& cells) {
  for (auto& c : cells) {
    c.extra_sim_s = std::numeric_limits<double>::quiet_NaN();
    for (const auto& base : cells)
      if (base.size_m == 0.0 && base.mode == c.mode && base.handling == c.handling) c.extra_sim_s = c.sim_s_mean - base.sim_s_mean;
  }
}

std::string disturbance_csv(const std::vector<DisturbanceCell>& cells) {
  std::string out = csv_row({"mode", "handling", "kind", "size_m", "problems", "disturbed", "moved_mm_mean", "solved",
                             "without_failure", "disturbed_solved", "disturbed_without_failure", "failures", "replans",
                             "sim_s_mean", "extra_sim_s"});
  for (const auto& c : cells)
    out += csv_row({c.mode, c.handling, c.kind, fixed(c.size_m, 4), std::to_string(c.problems), std::to_string(c.disturbed),
                    c.moved_mm_mean < 0.0 ? "" : fixed(c.moved_mm_mean, 1), std::to_string(c.solved), std::to_string(c.clean),
                    std::to_string(c.disturbed_solved), std::to_string(c.disturbed_clean), std::to_string(c.failures),
                    std::to_string(c.replans), fixed(c.sim_s_mean, 3), std::isnan(c.extra_sim_s) ? "" : fixed(c.extra_sim_s, 3)});
  return out;
}

std::string disturbance_markdown(const std::vector<DisturbanceCell>& cells) {
  std::vector<std::string> modes;
  for (const auto& c : cells)
    if (std::find(modes.begin(), modes.end(), c.mode) == modes.end()) modes.push_back(c.mode);
  std::string out;
  for (const auto& mode : modes) {
    out += "\n" + mode + ":\n\n"
           "| handling | " + kindOf(cells, mode) + " (cm) | disturbed | moved (mm) | solved | without failure | disturbed: without failure | "
           "failures | replans | extra sim (s) | most frequent cause |\n"
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const auto& c : cells) {
      if (c.mode != mode) continue;
      out += "| " + c.handling + " | " + size_text(c.size_m) + " | " + std::to_string(c.disturbed) + "/" + std::to_string(c.problems) +
             " | " + (c.moved_mm_mean < 0.0 ? "–" : fixed(c.moved_mm_mean, 1)) + " | " + share(c.solved, c.problems) + " | " +
             share(c.clean, c.problems) + " | " + share(c.disturbed_clean, c.disturbed) + " | " + std::to_string(c.failures) +
             " | " + std::to_string(c.replans) + " | " + (std::isnan(c.extra_sim_s) ? "–" : fixed(c.extra_sim_s, 2)) + " | " +
             (c.causes.empty() ? "–" : c.causes.front().first + " (" + std::to_string(c.causes.front().second) + ")") + " |\n";
    }
  }
  return out.empty() ? out : out.substr(1);
}

std::string disturbance_causes_csv(const std::vector<DisturbanceCell>& cells) {
  std::string out = csv_row({"mode", "handling", "size_m", "cause", "count"});
  for (const auto& c : cells)
    for (const auto& [cause, n] : c.causes) out += csv_row({c.mode, c.handling, fixed(c.size_m, 4), cause, std::to_string(n)});
  return out;
}

}  // namespace octamp::experiments
