#include "core/scenario/scenario_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <set>
#include <system_error>

#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/statespace/initial_states.hpp"

namespace octamp::scenario {

namespace {

std::string where(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

[[noreturn]] void fail(const std::string& file, const YAML::Node& n, const std::string& cause) {
  throw ScenarioError(where(file, n) + ": error: " + cause);
}

/// Rejects keys the format does not define, so a typo is not silently ignored.
void check_keys(const std::string& file, const YAML::Node& map, const std::set<std::string>& allowed,
                const std::string& what) {
  if (!map.IsMap()) fail(file, map, what + " must be a mapping");
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail(file, kv.first, "a key in " + what + " must be a name, not a list or mapping");
    const auto key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(file, kv.first, "unknown key '" + key + "' in " + what + " (expected one of: " + list + ")");
    }
  }
}

const YAML::Node required(const std::string& file, const YAML::Node& map, const std::string& key,
                          const std::string& what) {
  const YAML::Node n = map[key];
  if (!n) fail(file, map, what + " lacks the required key '" + key + "'");
  return n;
}

template <typename T>
T scalar(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(file, n, what + " must be a scalar");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(file, n, what + " has a value of the wrong type ('" + n.Scalar() + "')");
  }
}

template <typename T>
void optional(const std::string& file, const YAML::Node& map, const std::string& key, T& out) {
  if (const YAML::Node n = map[key]) out = scalar<T>(file, n, "'" + key + "'");
}

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

/// Parses the scenario's objects with its goal against the domain. The goal is checked inside a
/// generated problem, so a PddlError located in the goal is moved back to the goal file's own
/// line and column; one located before it (the objects) names the scenario's objects instead.
/// @returns the warnings the goal's problem text gives (the domain's are not repeated).
std::vector<pddl::PddlWarning> check_goal(const ScenarioSpec& spec, const pddl::Domain& d) {
  const std::string goal = spec.goal_text();
  const std::string text = problem_text(spec, {}, "scenario-check");
  const std::size_t at = text.rfind(goal);
  try {
    return pddl::parse_problem(text, spec.goal.string(), d).warnings;
  } catch (const pddl::PddlError& e) {
    if (at == std::string::npos) throw;
    const std::string head = text.substr(0, at);
    const int lines_before = static_cast<int>(std::count(head.begin(), head.end(), '\n'));
    const int first_line_shift = static_cast<int>(head.size() - (head.rfind('\n') + 1));
    pddl::SourceLocation w = e.where();
    if (w.line <= lines_before)
      throw ScenarioError(spec.file + ": error: the objects do not fit the domain: " + e.cause());
    if (w.line == lines_before + 1) w.column -= first_line_shift;
    w.line -= lines_before;
    throw pddl::PddlError(w, e.cause());
  }
}

}  // namespace

const ScenarioObject* ScenarioSpec::find_object(const std::string& name) const {
  for (const auto& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

const ScenarioObject& ScenarioSpec::object(const std::string& name) const {
  if (const ScenarioObject* o = find_object(name)) return *o;
  throw ScenarioError(file + ": error: unknown object '" + name + "'");
}

std::string ScenarioSpec::goal_text() const { return pddl::read_text_file(goal.string()); }

std::string problem_text(const ScenarioSpec& spec, const std::vector<std::string>& atoms, const std::string& name) {
  statespace::TaskObjects objects{spec.task, {}};
  for (const auto& o : spec.objects) objects.objects.emplace_back(o.name, o.type);
  for (const auto& p : spec.table_parts) objects.objects.emplace_back(p, "tablepart");
  return statespace::problem_text(objects, {atoms}, spec.goal_text(), name);
}

ScenarioSpec load_scenario(const std::filesystem::path& path, const std::filesystem::path& data_dir) {
  ScenarioSpec spec;
  spec.file = path.string();
  const std::string& f = spec.file;
  YAML::Node root;
  try {
    root = YAML::LoadFile(f);
  } catch (const YAML::BadFile&) {
    throw ScenarioError(f + ": error: cannot open file");
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(f + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        ": error: " + e.msg);
  }
  // the checks below name what is wrong; yaml-cpp's own conversions (a mapping where a name
  // belongs, a subscript of a scalar) are reported at their place in the file too, never let out
  try {
    check_keys(f, root,
               {"task", "scene", "domain", "goal", "table_parts", "objects", "water", "relations", "randomisation",
                "tolerances", "context"},
               "the scenario");
    auto resolve = [&](const YAML::Node& n, const std::string& what) {
      std::filesystem::path p = scalar<std::string>(f, n, what);
      if (p.is_relative()) p = data_dir / p;
      // the non-throwing form: a name the system refuses (too long, a component that is a
      // file) is this file's error, not a filesystem_error escaping the loader
      std::error_code ec;
      if (!std::filesystem::exists(p, ec))
        fail(f, n, what + " '" + p.string() + (ec ? "' cannot be looked up: " + ec.message() : "' does not exist"));
      return p;
    };
    spec.task = lower(scalar<std::string>(f, required(f, root, "task", "the scenario"), "'task'"));
    spec.scene = resolve(required(f, root, "scene", "the scenario"), "'scene'");
    spec.domain = resolve(required(f, root, "domain", "the scenario"), "'domain'");
    spec.goal = resolve(required(f, root, "goal", "the scenario"), "'goal'");

    const YAML::Node parts = required(f, root, "table_parts", "the scenario");
    if (!parts.IsSequence() || parts.size() == 0) fail(f, parts, "'table_parts' must be a non-empty list of part names");
    for (const auto& p : parts) spec.table_parts.push_back(lower(scalar<std::string>(f, p, "a table part")));

    const YAML::Node objects = required(f, root, "objects", "the scenario");
    if (!objects.IsSequence() || objects.size() == 0) fail(f, objects, "'objects' must be a non-empty list");
    std::set<std::string> names(spec.table_parts.begin(), spec.table_parts.end());
    for (const auto& o : objects) {
      check_keys(f, o, {"name", "type", "body", "holds_objects"}, "an object");
      ScenarioObject so;
      so.name = lower(scalar<std::string>(f, required(f, o, "name", "an object"), "'name'"));
      so.type = lower(scalar<std::string>(f, required(f, o, "type", "an object"), "'type'"));
      so.body = scalar<std::string>(f, required(f, o, "body", "an object"), "'body'");
      optional(f, o, "holds_objects", so.holds_objects);
      if (!names.insert(so.name).second) fail(f, o["name"], "duplicate object name '" + so.name + "'");
      spec.objects.push_back(std::move(so));
    }
    if (const YAML::Node w = root["water"]) {
      check_keys(f, w, {"container"}, "'water'");
      spec.water_container = scalar<std::string>(f, required(f, w, "container", "'water'"), "'container'");
      bool known = false;
      for (const auto& o : spec.objects) known = known || o.body == spec.water_container;
      if (!known) fail(f, w["container"], "water container '" + spec.water_container + "' is not one of the objects' bodies");
    }
    spec.vocabulary = predicates::Vocabulary::pouring();
    if (const YAML::Node r = root["relations"]) {
      check_keys(f, r, {"lateral"}, "'relations'");
      optional(f, r, "lateral", spec.vocabulary.lateral);
    }
    if (const YAML::Node r = root["randomisation"]) {
      check_keys(f, r, {"position_jitter", "yaw_jitter_deg", "settle_time", "drop_height"}, "'randomisation'");
      optional(f, r, "position_jitter", spec.randomisation.position_jitter);
      optional(f, r, "yaw_jitter_deg", spec.randomisation.yaw_jitter_deg);
      optional(f, r, "settle_time", spec.randomisation.settle_time);
      optional(f, r, "drop_height", spec.randomisation.drop_height);
      if (spec.randomisation.position_jitter < 0 || spec.randomisation.settle_time <= 0 ||
          spec.randomisation.yaw_jitter_deg < 0 || spec.randomisation.drop_height < 0)
        fail(f, r, "'position_jitter', 'yaw_jitter_deg' and 'drop_height' must be >= 0 and 'settle_time' > 0");
    }
    if (const YAML::Node t = root["tolerances"]) {
      check_keys(f, t, {"max_contact_gap", "min_water_particles", "containment_margin"}, "'tolerances'");
      optional(f, t, "max_contact_gap", spec.tolerances.max_contact_gap);
      optional(f, t, "min_water_particles", spec.tolerances.min_water_particles);
      optional(f, t, "containment_margin", spec.tolerances.containment_margin);
      if (spec.tolerances.max_contact_gap < 0 || spec.tolerances.min_water_particles < 1 ||
          spec.tolerances.containment_margin < 0)
        fail(f, t, "'max_contact_gap' and 'containment_margin' must be >= 0 and 'min_water_particles' >= 1");
    }

    std::map<std::string, int> target_lines;  // operator -> line, to point at a bad entry later
    if (const YAML::Node c = root["context"]) {
      check_keys(f, c, {"abstract_types", "schema_targets"}, "'context'");
      if (const YAML::Node t = c["abstract_types"]) {
        if (!t.IsSequence()) fail(f, t, "'abstract_types' must be a list of PDDL type names");
        for (const auto& n : t) spec.keying.abstract_types.push_back(lower(scalar<std::string>(f, n, "a type name")));
      }
      if (const YAML::Node t = c["schema_targets"]) {
        if (!t.IsMap()) fail(f, t, "'schema_targets' must map operator names to 1-based argument numbers");
        for (const auto& kv : t) {
          const std::string op = lower(scalar<std::string>(f, kv.first, "an operator name"));
          const int arg = scalar<int>(f, kv.second, "the target argument of '" + op + "'");
          if (arg < 1) fail(f, kv.second, "the target argument of '" + op + "' must be >= 1");
          spec.keying.schema_targets.emplace_back(op, arg);
          target_lines[op] = kv.first.Mark().line + 1;
        }
      }
    }

    // The goal must parse against the domain with exactly these objects.
    try {
      const auto d = pddl::load_domain(spec.domain.string());
      for (const auto& [op, arg] : spec.keying.schema_targets) {
        const pddl::ActionSchema* found = nullptr;
        for (const auto& a : d.actions)
          if (a.name == op) found = &a;
        const std::string at = f + ":" + std::to_string(target_lines[op]) + ": error: ";
        if (!found) throw ScenarioError(at + "'schema_targets' names '" + op + "', which the domain '" +
                                        spec.domain.string() + "' does not define");
        if (arg > static_cast<int>(found->params.size()))
          throw ScenarioError(at + "'" + op + "' has " + std::to_string(found->params.size()) +
                              " parameters, so argument " + std::to_string(arg) + " cannot be its target");
      }
      for (const auto& t : spec.keying.abstract_types) {
        bool declared = false;
        for (const auto& o : spec.objects) declared = declared || o.type == t;
        if (!declared) throw ScenarioError(f + ": error: 'abstract_types' lists '" + t + "', the type of no object");
      }
      if (d.name != spec.task)
        throw ScenarioError(f + ": error: task '" + spec.task + "' but the domain '" + spec.domain.string() +
                            "' is '" + d.name + "'");
      for (const auto& w : d.warnings) spec.pddl_warnings.push_back(w.str());
      for (const auto& w : check_goal(spec, d)) spec.pddl_warnings.push_back(w.str());
    } catch (const pddl::PddlError& e) {
      throw ScenarioError(f + ": error: the goal or objects do not fit the domain: " + e.what());
    }
    return spec;
  } catch (const YAML::Exception& e) {
    throw ScenarioError(f + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        ": error: " + e.msg);
  }
}

int ContextKeying::target_argument(const std::string& action) const {
  for (const auto& [op, arg] : schema_targets)
    if (op == action) return arg - 1;
  return 0;
}

ScenarioSpec load_task_scenario(const std::string& task, const std::filesystem::path& data_dir) {
  return load_scenario(data_dir / "scenarios" / task / "scenario.yaml", data_dir);
}

}  // namespace octamp::scenario
