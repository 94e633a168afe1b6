#include "core/execution/execution_report.hpp"

#include "core/execution/json_text.hpp"

#include <charconv>
#include <cstdio>

namespace octamp::execution {

namespace {

std::string number(double v) {
  char buf[32];
  // shortest round-trip digits: the same run prints the same text on every machine
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string to_json(const ProblemReport& r, JsonTimings timings) {
  const bool t = timings == JsonTimings::Include;
  std::string o = "{";
  o += "\"task\": " + json_string(r.task) + ", \"seed\": " + std::to_string(r.seed) + ", \"mode\": " + json_string(r.mode);
  o += ", \"solved\": " + std::string(r.solved ? "true" : "false");
  o += ", \"plan_length\": " + std::to_string(r.plan_length);
  o += ", \"demonstrations\": " + std::to_string(r.demonstrations);
  o += ", \"failures\": " + std::to_string(r.failures);
  o += ", \"replans\": " + std::to_string(r.replans);
  o += ", \"refusals\": " + std::to_string(r.refusals);
  o += ", \"new_acs\": " + std::to_string(r.new_acs);
  o += ", \"acs_total\": " + std::to_string(r.acs_total);
  o += ", \"sim_seconds\": " + number(r.sim_seconds);
  if (t) o += ", \"wall_seconds\": " + number(r.wall_seconds) + ", \"plan_ms\": " + number(r.plan_ms);
  o += ", \"end\": " + json_string(r.end);
  o += ", \"events\": [";
  for (std::size_t i = 0; i < r.events.size(); ++i) o += (i ? ", " : "") + json_string(r.events[i]);
  o += "], \"plans\": [";
  for (std::size_t i = 0; i < r.plans.size(); ++i) {
    const PlanRecord& p = r.plans[i];
    o += (i ? ", {" : "{") + std::string("\"length\": ") + std::to_string(p.length) +
         ", \"solved\": " + (p.solved ? "true" : "false") + ", \"avoided\": " + std::to_string(p.avoided) +
         ", \"refusals_ignored\": " + (p.refusals_ignored ? "true" : "false") + "}";
  }
  o += "], \"initial_state\": [";
  for (std::size_t i = 0; i < r.initial_state.size(); ++i) o += (i ? ", " : "") + json_string(r.initial_state[i]);
  o += "], \"actions\": [";
  for (std::size_t i = 0; i < r.actions.size(); ++i) {
    const ActionRecord& a = r.actions[i];
    o += i ? ", {" : "{";
    o += "\"step\": " + std::to_string(a.step) + ", \"plan\": " + std::to_string(a.plan);
    o += ", \"action\": " + json_string(a.action) + ", \"key\": " + json_string(a.key);
    o += ", \"demonstrated\": " + std::string(a.demonstrated ? "true" : "false");
    o += ", \"outcome\": " + std::string(a.ok ? "\"ok\"" : "\"failed\"");
    o += ", \"cause\": " + (a.cause.empty() ? std::string("null") : json_string(a.cause));
    o += ", \"sim_seconds\": " + number(a.sim_seconds);
    if (t) {
      o += ", \"wall_seconds\": " + number(a.wall_seconds);
      o += ", \"timings_ms\": {\"query\": " + number(a.timings.query_ms) + ", \"traversal\": " +
           number(a.timings.traversal_ms) + ", \"trajectory\": " + number(a.timings.trajectory_ms) + "}";
    }
    o += "}";
  }
  return o + "]}";
}

}  // namespace octamp::execution
