#include "core/scenario/scenario_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <system_error>

#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/statespace/initial_states.hpp"
#include "core/statespace/reachable_states.hpp"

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


/// One literal of 'keep': "(pred arg ...)" or "(not (pred arg ...))", checked against the
/// domain's predicates and the scenario's objects. @returns (atom text, negated).
std::pair<std::string, bool> keep_literal(const ScenarioSpec& spec, const pddl::Domain& d, const std::string& text,
                                          int line) {
  const std::string at = spec.file + ":" + std::to_string(line) + ": error: ";
  std::string t = text;
  bool negated = false;
  const auto words_of = [](const std::string& inner) {
    std::vector<std::string> w;
    std::string cur;
    for (char c : inner) {
      if (c == ' ' || c == '\t') {
        if (!cur.empty()) w.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (!cur.empty()) w.push_back(cur);
    return w;
  };
  const auto unwrap = [](const std::string& s) -> std::optional<std::string> {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    if (b == std::string::npos || s[b] != '(' || s[e] != ')') return std::nullopt;
    return s.substr(b + 1, e - b - 1);
  };
  auto inner = unwrap(t);
  if (inner && inner->rfind("not", 0) == 0 && inner->size() > 3 && (*inner)[3] != '-' && (*inner)[3] != '_') {
    negated = true;
    inner = unwrap(inner->substr(3));
  }
  if (!inner) throw ScenarioError(at + "'keep' atom '" + text + "' is not of the form (predicate arg ...) or (not (...))");
  const auto w = words_of(*inner);
  if (w.empty()) throw ScenarioError(at + "'keep' atom '" + text + "' names no predicate");
  const pddl::PredicateDecl* pred = nullptr;
  for (const auto& p : d.predicates)
    if (p.name == w[0]) pred = &p;
  if (!pred) throw ScenarioError(at + "'keep' names the predicate '" + w[0] + "', which the domain does not declare");
  if (pred->params.size() + 1 != w.size())
    throw ScenarioError(at + "'keep' atom '" + text + "': '" + w[0] + "' takes " + std::to_string(pred->params.size()) +
                        " arguments");
  std::string atom = "(" + w[0];
  for (std::size_t i = 1; i < w.size(); ++i) {
    bool known = spec.find_object(w[i]) != nullptr ||
                 std::find(spec.table_parts.begin(), spec.table_parts.end(), w[i]) != spec.table_parts.end();
    for (const auto& c : d.constants) known = known || c.name == w[i];
    if (!known) throw ScenarioError(at + "'keep' names the object '" + w[i] + "', which is neither the scenario's nor a constant of the domain");
    atom += " " + w[i];
  }
  return {atom + ")", negated};
}

/// The atoms of one line of an order file: "(a b c) (d e)" -> sorted {"(a b c)", "(d e)"}, each
/// with single spaces. @returns nullopt for a line that is not a list of atoms.
std::optional<std::vector<std::string>> atoms_of_line(const std::string& line) {
  std::vector<std::string> atoms;
  std::size_t i = 0;
  while (true) {
    i = line.find_first_not_of(" \t\r", i);
    if (i == std::string::npos) break;
    if (line[i] != '(') return std::nullopt;
    const std::size_t close = line.find(')', i);
    if (close == std::string::npos || line.find('(', i + 1) < close) return std::nullopt;
    std::string atom = "(";
    std::string word;
    for (std::size_t k = i + 1; k <= close; ++k) {
      const char c = line[k];
      if (c == ' ' || c == '\t' || c == ')') {
        if (!word.empty()) atom += (atom.size() > 1 ? " " : "") + lower(word);
        word.clear();
      } else {
        word += c;
      }
    }
    atoms.push_back(atom + ")");
    i = close + 1;
  }
  std::sort(atoms.begin(), atoms.end());
  return atoms;
}

/// `states` in the order the file `order` lists them; every line must be one of them, each once.
std::vector<statespace::SymbolicState> in_listed_order(const std::string& order,
                                                       const std::vector<statespace::SymbolicState>& states) {
  std::ifstream in(order);
  if (!in) throw ScenarioError(order + ": error: cannot open file");
  std::map<std::vector<std::string>, int> listed;  // state -> line
  std::vector<statespace::SymbolicState> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto atoms = atoms_of_line(line);
    const std::string at = order + ":" + std::to_string(n) + ": error: ";
    if (!atoms || atoms->empty()) throw ScenarioError(at + "not a list of atoms such as (in hand air) (on tablel air)");
    if (!std::binary_search(states.begin(), states.end(), statespace::SymbolicState{*atoms},
                            [](const statespace::SymbolicState& a, const statespace::SymbolicState& b) { return a.atoms < b.atoms; }))
      throw ScenarioError(at + "this is not one of the " + std::to_string(states.size()) + " initial states 'initial_states' reaches");
    if (const auto [it, fresh] = listed.emplace(*atoms, n); !fresh)
      throw ScenarioError(at + "the same state as line " + std::to_string(it->second));
    out.push_back({*atoms});
  }
  if (out.size() != states.size()) {
    std::string missing;
    for (const auto& s : states)
      if (!listed.count(s.atoms)) {
        for (const auto& a : s.atoms) missing += (missing.empty() ? "" : " ") + a;
        break;
      }
    throw ScenarioError(order + ": error: lists " + std::to_string(out.size()) + " of the " + std::to_string(states.size()) +
                        " initial states; the first missing: " + missing);
  }
  return out;
}

/// The states of `spec.state_space`. The reference problem's :init is read with the scenario's
/// own objects, so it may not name others.
std::vector<statespace::SymbolicState> enumerate_initial_states(const ScenarioSpec& spec, const pddl::Domain& d,
                                                                const std::vector<int>& keep_lines) {
  const std::string from = spec.state_space.reachable_from.string();
  pddl::Problem reference;
  try {
    reference = pddl::load_problem(from, d);
  } catch (const pddl::PddlError& e) {
    throw ScenarioError(spec.file + ": error: 'reachable_from' names a problem that does not read: " + e.what());
  }
  std::vector<std::string> init;
  for (const auto& a : reference.init) init.push_back(a.str());
  pddl::Problem own;
  try {
    own = pddl::parse_problem(problem_text(spec, init, "initial-states"), from, d);
  } catch (const pddl::PddlError& e) {
    throw ScenarioError(spec.file + ": error: the init of '" + from + "' does not fit the scenario's objects: " + e.cause());
  }
  statespace::StateFilter filter;
  for (std::size_t i = 0; i < spec.state_space.keep.size(); ++i) {
    const auto [atom, negated] = keep_literal(spec, d, spec.state_space.keep[i], keep_lines[i]);
    (negated ? filter.hold_not : filter.hold).push_back(atom);
  }
  std::vector<statespace::SymbolicState> states;
  try {
    states = statespace::reachable_states(d, own, filter);
  } catch (const std::length_error& e) {
    throw ScenarioError(spec.file + ": error: 'initial_states': " + e.what());
  }
  if (states.empty())
    throw ScenarioError(spec.file + ": error: no state reachable from the init of '" + from + "' satisfies 'keep'");
  if (spec.state_space.order.empty()) return states;
  return in_listed_order(spec.state_space.order.string(), states);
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

const SkillUse* ScenarioSpec::skill_for(const std::string& op) const {
  for (const auto& u : teacher_skills)
    if (u.op == op) return &u;
  return nullptr;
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
                "tolerances", "context", "initial_states", "teacher"},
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

    const YAML::Node states = required(f, root, "initial_states", "the scenario");
    check_keys(f, states, {"reachable_from", "keep", "order"}, "'initial_states'");
    spec.state_space.reachable_from = resolve(required(f, states, "reachable_from", "'initial_states'"), "'reachable_from'");
    if (const YAML::Node o = states["order"]) spec.state_space.order = resolve(o, "'order'");
    std::vector<int> keep_lines;
    if (const YAML::Node k = states["keep"]) {
      if (!k.IsSequence()) fail(f, k, "'keep' must be a list of atoms such as \"(in hand air)\" or \"(not (in hand air))\"");
      for (const auto& a : k) {
        spec.state_space.keep.push_back(lower(scalar<std::string>(f, a, "an atom of 'keep'")));
        keep_lines.push_back(a.Mark().line + 1);
      }
    }

    if (const YAML::Node t = root["teacher"]) {
      if (!t.IsMap()) fail(f, t, "'teacher' must map operator names to {skill: NAME, ...}");
      for (const auto& kv : t) {
        SkillUse use;
        use.op = lower(scalar<std::string>(f, kv.first, "an operator name"));
        use.line = kv.first.Mark().line + 1;
        const YAML::Node d = kv.second;
        check_keys(f, d, {"skill", "object", "target", "grip", "rest", "upright", "lift_clear"}, "the skill of '" + use.op + "'");
        use.skill = lower(scalar<std::string>(f, required(f, d, "skill", "the skill of '" + use.op + "'"), "'skill'"));
        optional(f, d, "object", use.object);
        optional(f, d, "target", use.target);
        optional(f, d, "grip", use.grip);
        optional(f, d, "rest", use.rest);
        optional(f, d, "upright", use.upright);
        optional(f, d, "lift_clear", use.lift_clear);
        if (use.object < 1 || use.target < 0) fail(f, d, "'object' must be >= 1 and 'target' >= 0 (1-based arguments)");
        for (const auto& u : spec.teacher_skills)
          if (u.op == use.op) fail(f, kv.first, "the skill of '" + use.op + "' is declared twice");
        spec.teacher_skills.push_back(std::move(use));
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
      for (const auto& use : spec.teacher_skills) {
        const pddl::ActionSchema* found = nullptr;
        for (const auto& a : d.actions)
          if (a.name == use.op) found = &a;
        const std::string at = f + ":" + std::to_string(use.line) + ": error: ";
        if (!found) throw ScenarioError(at + "'teacher' names '" + use.op + "', which the domain '" + spec.domain.string() +
                                        "' does not define");
        const int n = static_cast<int>(found->params.size());
        if (use.object > n || use.target > n)
          throw ScenarioError(at + "'" + use.op + "' has " + std::to_string(n) + " parameters, fewer than its skill's 'object' or 'target' argument");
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
      spec.initial_states = enumerate_initial_states(spec, d, keep_lines);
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
