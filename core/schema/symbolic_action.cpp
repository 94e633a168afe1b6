#include "core/schema/symbolic_action.hpp"

#include <cctype>
#include <cstdint>
#include <iterator>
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
  return ActionContextKey{{}, std::move(now), {}, KeyKind::SingleAction, {}, {}};
}

std::string ActionContextKey::str() const {
  if (kind == KeyKind::SingleAction) return "* | " + now.str() + " | *";
  const auto part = [](const std::string& text) { return text.empty() ? std::string("-") : text; };
  return part(before_text()) + " | " + part(now.str()) + " | " + part(after_text());
}

std::string ActionContextKey::before_text() const {
  std::string s;
  for (auto a = earlier.rbegin(); a != earlier.rend(); ++a) s += a->str() + " ; ";
  return s + pre.str();
}

std::string ActionContextKey::after_text() const {
  std::string s = post.str();
  for (const auto& a : later) s += " ; " + a.str();
  return s;
}

ActionContextKey ActionContextKey::from_texts(std::string_view before, std::string_view now_text,
                                              std::string_view after, KeyKind kind) {
  const auto split = [](std::string_view text) {
    std::vector<SymbolicAction> actions;
    for (std::size_t start = 0;;) {
      const std::size_t end = text.find(';', start);
      actions.push_back(SymbolicAction::parse(text.substr(start, end == std::string_view::npos ? end : end - start)));
      if (end == std::string_view::npos) break;
      start = end + 1;
    }
    return actions;
  };
  ActionContextKey key;
  key.kind = kind;
  key.now = SymbolicAction::parse(now_text);
  std::vector<SymbolicAction> b = split(before);
  key.pre = std::move(b.back());
  for (std::size_t i = b.size() - 1; i-- > 0;) key.earlier.push_back(std::move(b[i]));
  std::vector<SymbolicAction> a = split(after);
  key.post = std::move(a.front());
  key.later.assign(std::make_move_iterator(a.begin() + 1), std::make_move_iterator(a.end()));
  return key;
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

ActionContextKey context_window(std::span<const SymbolicAction> plan, std::size_t t, int k) {
  ActionContextKey key = context_at(plan, t);
  const std::size_t reach = k < 0 ? plan.size() : static_cast<std::size_t>(k);
  for (std::size_t d = 2; d <= reach && d <= t; ++d) key.earlier.push_back(plan[t - d]);
  for (std::size_t d = 2; d <= reach && t + d < plan.size(); ++d) key.later.push_back(plan[t + d]);
  return key;
}

ActionContextKey abstract(const ActionContextKey& key, const ObjectAbstraction& abstraction) {
  ActionContextKey out{abstract(key.pre, abstraction), abstract(key.now, abstraction), abstract(key.post, abstraction),
                       key.kind, {}, {}};
  for (const auto& a : key.earlier) out.earlier.push_back(abstract(a, abstraction));
  for (const auto& a : key.later) out.later.push_back(abstract(a, abstraction));
  return out;
}

std::string schema_label(const ActionContextKey& key) {
  if (key.kind == KeyKind::SingleAction) return "sa__" + join_label(key.now);
  std::string label = join_label(key.pre) + "__" + join_label(key.now) + "__" + join_label(key.post);
  if (key.earlier.empty() && key.later.empty()) return label;
  // a wide window's label keeps the paper's three parts readable and names the rest by a
  // stable hash (FNV-1a), so that a whole plan's key stays a usable name
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : key.before_text() + "|" + key.after_text()) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  static constexpr char kHex[] = "0123456789abcdef";
  label += "__w" + std::to_string(key.earlier.size()) + "_" + std::to_string(key.later.size()) + "_";
  for (int i = 60; i >= 0; i -= 4) label += kHex[(h >> i) & 0xF];
  return label;
}

}  // namespace octamp::schema
