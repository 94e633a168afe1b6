#include "core/execution/execution_report.hpp"

#include <nlohmann/json.hpp>

namespace octamp::execution {


std::string to_json(const ProblemReport& r, JsonTimings timings) {
  // one line, keys in this order: a report is read by eye as often as by a program
  const bool t = timings == JsonTimings::Include;
  nlohmann::ordered_json o;
  o["task"] = r.task;
  o["seed"] = r.seed;
  o["mode"] = r.mode;
  o["solved"] = r.solved;
  o["plan_length"] = r.plan_length;
  o["demonstrations"] = r.demonstrations;
  o["failures"] = r.failures;
  o["replans"] = r.replans;
  o["refusals"] = r.refusals;
  o["new_acs"] = r.new_acs;
  o["acs_total"] = r.acs_total;
  o["sim_seconds"] = r.sim_seconds;
  if (t) {
    o["wall_seconds"] = r.wall_seconds;
    o["plan_ms"] = r.plan_ms;
  }
  o["end"] = r.end;
  o["events"] = r.events;
  o["disturbances"] = nlohmann::ordered_json::array();
  for (const DisturbanceRecord& d : r.disturbances)
    o["disturbances"].push_back({{"spec", d.spec}, {"happened", d.happened}, {"moved_m", d.moved_m}});
  o["plans"] = nlohmann::ordered_json::array();
  for (const PlanRecord& p : r.plans)
    o["plans"].push_back({{"length", p.length}, {"solved", p.solved}, {"avoided", p.avoided}, {"refusals_ignored", p.refusals_ignored}});
  o["initial_state"] = r.initial_state;
  o["actions"] = nlohmann::ordered_json::array();
  for (const ActionRecord& a : r.actions) {
    nlohmann::ordered_json j;
    j["step"] = a.step;
    j["plan"] = a.plan;
    j["action"] = a.action;
    j["key"] = a.key;
    j["demonstrated"] = a.demonstrated;
    j["outcome"] = a.ok ? "ok" : "failed";
    j["cause"] = a.cause.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(a.cause);
    j["sim_seconds"] = a.sim_seconds;
    if (t) {
      j["wall_seconds"] = a.wall_seconds;
      j["timings_ms"] = {{"query", a.timings.query_ms}, {"traversal", a.timings.traversal_ms}, {"trajectory", a.timings.trajectory_ms}};
    }
    o["actions"].push_back(std::move(j));
  }
  return o.dump();
}

}  // namespace octamp::execution
