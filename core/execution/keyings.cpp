#include "core/execution/keyings.hpp"

#include <algorithm>
#include <stdexcept>

namespace octamp::execution {

namespace {

constexpr int kMaxWindow = 9;

schema::SymbolicAction operator_only(const schema::SymbolicAction& a) { return {a.name, {}}; }

const schema::ObjectAbstraction& classes_of(const KeyRequest& r) {
  if (r.classes == nullptr) throw std::logic_error("keying ac-classes: the scene's shape classes were not given");
  return *r.classes;
}

CustomKeying window(int k) {
  const std::string name = k < 0 ? "ac-plan" : "ac-window-" + std::to_string(k);
  return {name, [k](const KeyRequest& r) { return schema::abstract(schema::context_window(r.plan, r.t, k), *r.abstraction); },
          {}};
}

// "layout tablel bottle tabler air": what stands on each table part the action does not name,
// from the facts believed as the step begins ("air" for a free part)
schema::SymbolicAction layout(const KeyRequest& r, const schema::SymbolicAction& action) {
  schema::SymbolicAction out{"layout", {}};
  for (const auto& part : r.table_parts) {
    if (std::find(action.args.begin(), action.args.end(), part) != action.args.end()) continue;
    std::string on = "air";
    for (const auto& f : r.facts) {
      const schema::SymbolicAction atom = schema::SymbolicAction::parse(f);
      if (atom.name == "on" && atom.args.size() == 2 && atom.args[0] == part) {
        on = atom.args[1];
        break;
      }
    }
    out.args.push_back(part);
    out.args.push_back((*r.abstraction)(on));
  }
  return out;
}

// a_t and the layout of the other parts, as a context key: "- | a_t | layout …"
schema::ActionContextKey layout_key(const KeyRequest& r) {
  if (r.facts.empty()) throw std::logic_error("keying with a layout: the step's facts were not given");
  const schema::SymbolicAction& now = schema::context_at(r.plan, r.t).now;
  schema::ActionContextKey k;
  k.now = schema::abstract(now, *r.abstraction);
  k.post = layout(r, now);
  return k;
}

int window_size(const std::string& name) {
  const std::string prefix = "ac-window-";
  if (name.size() != prefix.size() + 1 || name.compare(0, prefix.size(), prefix) != 0) return 0;
  const char d = name.back();
  return d >= '2' && d <= '0' + kMaxWindow ? d - '0' : 0;
}

}  // namespace

const std::vector<KeyingInfo>& builtin_keyings() {
  static const std::vector<KeyingInfo> all{
      {"ac", "a_{t-1}, a_t, a_{t+1}, objects as the scenario's abstraction names them (the paper's action context)"},
      {"sa", "a_t alone, objects as the scenario's abstraction names them (the paper's single-action baseline)"},
      {"ac-operators", "a_t as in ac; of a_{t-1} and a_{t+1} only their operators"},
      {"ac-labels", "a_{t-1}, a_t, a_{t+1} with every object by its own label (no abstraction)"},
      {"ac-classes",
       "a_{t-1}, a_t, a_{t+1} with objects and table parts by shape class: those of the same shape and size in "
       "the model share a class, the others keep their label"},
      {"ac-window-K", "a_{t-K} … a_{t+K} (K = 2 … 9), objects as in ac"},
      {"ac-plan", "the whole plan around a_t, objects as in ac"},
      {"sa-layout",
       "a_t, objects as in sa, and what stands on each table part a_t does not name, read from the facts as the step "
       "begins (the neighbour a side motion may strike)"},
      {"sa-refine",
       "a_t as in sa until the motion stored for it fails or its rehearsal strikes in the present scene; from then on "
       "that action is keyed as in sa-layout (the split is kept in the database)"},
  };
  return all;
}

std::vector<std::string> builtin_keying_names() {
  std::vector<std::string> names;
  for (const auto& k : builtin_keyings()) {
    if (k.name != "ac-window-K") {
      names.push_back(k.name);
      continue;
    }
    for (int w = 2; w <= kMaxWindow; ++w) names.push_back("ac-window-" + std::to_string(w));
  }
  return names;
}

std::string builtin_keying_list() {
  std::string s;
  for (const auto& k : builtin_keyings()) s += (s.empty() ? "" : ", ") + k.name;
  return s;
}

bool is_builtin_keying(const std::string& name) {
  for (const auto& n : builtin_keying_names())
    if (n == name) return true;
  return false;
}

KeyingChoice keying_by_name(const std::string& name) {
  if (name == "ac") return {schema::KeyKind::Context, {}};
  if (name == "sa") return {schema::KeyKind::SingleAction, {}};
  if (name == "ac-operators")
    return {schema::KeyKind::Context, {name, [](const KeyRequest& r) {
                                         schema::ActionContextKey k = schema::abstract(schema::context_at(r.plan, r.t), *r.abstraction);
                                         k.pre = operator_only(k.pre);
                                         k.post = operator_only(k.post);
                                         return k;
                                       },
                                       {}}};
  if (name == "ac-labels")
    return {schema::KeyKind::Context, {name, [](const KeyRequest& r) { return schema::context_at(r.plan, r.t); }, {}}};
  if (name == "ac-classes")
    return {schema::KeyKind::Context,
            {name, [](const KeyRequest& r) { return schema::abstract(schema::context_at(r.plan, r.t), classes_of(r)); }, {}}};
  if (name == "ac-plan") return {schema::KeyKind::Context, window(-1)};
  if (name == "sa-layout") return {schema::KeyKind::Context, {name, layout_key, {}}};
  if (name == "sa-refine")
    return {schema::KeyKind::SingleAction,
            {name,
             [](const KeyRequest& r) {
               return schema::ActionContextKey::single_action(schema::abstract(schema::context_at(r.plan, r.t).now, *r.abstraction));
             },
             layout_key}};
  if (const int k = window_size(name); k > 0) return {schema::KeyKind::Context, window(k)};
  throw std::invalid_argument("unknown keying '" + name + "' (the built-in ones: " + builtin_keying_list() + ")");
}

}  // namespace octamp::execution
