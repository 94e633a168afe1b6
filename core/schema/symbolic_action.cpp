#include "core/schema/symbolic_action.hpp"

#include <cctype>
#include <stdexcept>

namespace octamp::schema {

namespace {

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_';
}

std::string join_label(const SymbolicAction& a) {
  if (a.empty()) return "none";
  std::string s = a.name;
  for (const auto& arg : a.args) s += "_" + arg;
  return s;
}

}  // namespace

std::string SymbolicAction::str() const {
  std::string s = name;
  for (const auto& a : args) s += " " + a;
  return s;
}

SymbolicAction SymbolicAction::parse(std::string_view text) {
  std::string_view t = text;
  const auto trim = [](std::string_view v) {
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.remove_suffix(1);
    return v;
  };
  t = trim(t);
  if (t == "-") return {};  // the empty action as ActionContextKey::str() prints it
  if (!t.empty() && t.front() == '(') {
    if (t.back() != ')') throw std::invalid_argument("symbolic action '" + std::string(text) + "': missing ')'");
    t = trim(t.substr(1, t.size() - 2));
  }
  SymbolicAction out;
  std::size_t i = 0;
  while (i < t.size()) {
    if (std::isspace(static_cast<unsigned char>(t[i]))) {
      ++i;
      continue;
    }
    std::string word;
    for (; i < t.size() && !std::isspace(static_cast<unsigned char>(t[i])); ++i) {
      if (!name_char(t[i]))
        throw std::invalid_argument("symbolic action '" + std::string(text) + "': unexpected character '" +
                                    std::string(1, t[i]) + "'");
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(t[i])));
    }
    if (out.name.empty())
      out.name = std::move(word);
    else
      out.args.push_back(std::move(word));
  }
  return out;
}

ObjectAbstraction identity_abstraction() {
  return [](const std::string& o) { return o; };
}

ObjectAbstraction abstraction_from_map(std::map<std::string, std::string> classes) {
  return [classes = std::move(classes)](const std::string& o) {
    const auto it = classes.find(o);
    return it == classes.end() ? o : it->second;
  };
}

SymbolicAction abstract(const SymbolicAction& action, const ObjectAbstraction& abstraction) {
  SymbolicAction out{action.name, {}};
  out.args.reserve(action.args.size());
  for (const auto& a : action.args) out.args.push_back(abstraction(a));
  return out;
}

ActionContextKey ActionContextKey::single_action(SymbolicAction now) {
  return ActionContextKey{{}, std::move(now), {}, KeyKind::SingleAction};
}

std::string ActionContextKey::str() const {
  if (kind == KeyKind::SingleAction) return "* | " + now.str() + " | *";
  const auto part = [](const SymbolicAction& a) { return a.empty() ? std::string("-") : a.str(); };
  return part(pre) + " | " + part(now) + " | " + part(post);
}

ActionContextKey context_at(std::span<const SymbolicAction> plan, std::size_t t) {
  if (t >= plan.size())
    throw std::out_of_range("context_at: step " + std::to_string(t) + " of a plan with " +
                            std::to_string(plan.size()) + " actions");
  ActionContextKey key;
  key.now = plan[t];
  if (t > 0) key.pre = plan[t - 1];
  if (t + 1 < plan.size()) key.post = plan[t + 1];
  return key;
}

ActionContextKey abstract(const ActionContextKey& key, const ObjectAbstraction& abstraction) {
  return ActionContextKey{abstract(key.pre, abstraction), abstract(key.now, abstraction),
                          abstract(key.post, abstraction), key.kind};
}

std::string schema_label(const ActionContextKey& key) {
  if (key.kind == KeyKind::SingleAction) return "sa__" + join_label(key.now);
  return join_label(key.pre) + "__" + join_label(key.now) + "__" + join_label(key.post);
}

}  // namespace octamp::schema
