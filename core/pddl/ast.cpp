#include "core/pddl/ast.hpp"

#include <algorithm>

namespace octamp::pddl {

std::vector<std::string> warning_texts(const std::vector<PddlWarning>& warnings) {
  std::vector<std::string> out;
  out.reserve(warnings.size());
  for (const auto& w : warnings) out.push_back(w.str());
  return out;
}

std::string Atom::str() const {
  std::string s = "(" + predicate;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

std::string Literal::str() const { return negated ? "(not " + atom.str() + ")" : atom.str(); }

Condition Condition::of_atom(Atom a) {
  Condition c;
  c.kind = Kind::Atom;
  c.where = a.where;
  c.atom = std::move(a);
  return c;
}

Condition Condition::negation(Condition inner) {
  Condition c;
  c.kind = Kind::Not;
  c.where = inner.where;
  c.parts.push_back(std::move(inner));
  return c;
}

std::optional<std::vector<Literal>> Condition::as_literals() const {
  std::vector<Literal> out;
  // an explicit stack instead of recursion: nested ands are flattened in order
  std::vector<const Condition*> todo{this};
  while (!todo.empty()) {
    const Condition* c = todo.back();
    todo.pop_back();
    if (c->kind == Kind::Atom) {
      out.push_back({c->atom, false});
    } else if (c->kind == Kind::Not && c->parts.front().kind == Kind::Atom) {
      out.push_back({c->parts.front().atom, true});
    } else if (c->kind == Kind::And) {
      for (auto it = c->parts.rbegin(); it != c->parts.rend(); ++it) todo.push_back(&*it);
    } else {
      return std::nullopt;
    }
  }
  return out;
}

bool Condition::is_conjunction_of_literals() const {
  switch (kind) {
    case Kind::Atom: return true;
    case Kind::Not: return parts.front().kind == Kind::Atom;
    case Kind::And:
      return std::all_of(parts.begin(), parts.end(), [](const Condition& c) { return c.is_conjunction_of_literals(); });
    default: return false;
  }
}

std::string Condition::str() const {
  auto vars_text = [&] {
    std::string s = "(";
    for (std::size_t i = 0; i < vars.size(); ++i) s += (i ? " " : "") + vars[i].name + " - " + vars[i].type;
    return s + ")";
  };
  auto parts_text = [&] {
    std::string s;
    for (const auto& p : parts) s += " " + p.str();
    return s;
  };
  switch (kind) {
    case Kind::Atom: return atom.str();
    case Kind::Not: return "(not" + parts_text() + ")";
    case Kind::And: return "(and" + parts_text() + ")";
    case Kind::Or: return "(or" + parts_text() + ")";
    case Kind::Imply: return "(imply" + parts_text() + ")";
    case Kind::Exists: return "(exists " + vars_text() + parts_text() + ")";
    case Kind::Forall: return "(forall " + vars_text() + parts_text() + ")";
  }
  return "?";
}

const PredicateDecl* Domain::find_predicate(const std::string& n) const {
  for (const auto& p : predicates)
    if (p.name == n) return &p;
  return nullptr;
}

bool Domain::is_derived(const std::string& n) const {
  return std::any_of(axioms.begin(), axioms.end(), [&](const Axiom& a) { return a.head.predicate == n; });
}

const PredicateDecl* Domain::find_function(const std::string& n) const {
  for (const auto& f : functions)
    if (f.name == n) return &f;
  return nullptr;
}

const ActionSchema* Domain::find_action(const std::string& n) const {
  for (const auto& a : actions)
    if (a.name == n) return &a;
  return nullptr;
}

std::vector<std::string> either_members(const std::string& type) {
  static const std::string kPrefix = "(either ";
  if (type.compare(0, kPrefix.size(), kPrefix) != 0) return {type};
  std::vector<std::string> out;
  std::size_t i = kPrefix.size();
  while (i < type.size() && type[i] != ')') {
    const std::size_t j = type.find_first_of(" )", i);
    out.push_back(type.substr(i, j - i));
    i = type[j] == ' ' ? j + 1 : j;
  }
  return out;
}

bool Domain::is_subtype(const std::string& type, const std::string& ancestor) const {
  if (ancestor == "object" || type == ancestor) return true;
  if (ancestor.front() == '(') {
    for (const auto& m : either_members(ancestor))
      if (is_subtype(type, m)) return true;
    return false;
  }
  if (type.front() == '(') {
    for (const auto& m : either_members(type))
      if (is_subtype(m, ancestor)) return true;
    return false;
  }
  // Up the parent chain without allocating (most types have one parent); a type with several
  // parents tries each. The parser rejects cycles; the step bound guards against misuse.
  const std::string* t = &type;
  for (std::size_t steps = 0; steps <= type_parents.size() + 1; ++steps) {
    if (*t == ancestor) return true;
    const auto it = type_parents.find(*t);
    if (it == type_parents.end() || it->second.empty()) return false;
    if (it->second.size() > 1) {
      for (const auto& parent : it->second)
        if (is_subtype(parent, ancestor)) return true;
      return false;
    }
    t = &it->second.front();
  }
  return false;
}

const TypedName* Problem::find_object(const std::string& n) const {
  for (const auto& o : objects)
    if (o.name == n) return &o;
  return nullptr;
}

}  // namespace octamp::pddl
