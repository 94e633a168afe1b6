#include "core/pddl/ast.hpp"

namespace octamp::pddl {

std::string Atom::str() const {
  std::string s = "(" + predicate;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

std::string Literal::str() const { return negated ? "(not " + atom.str() + ")" : atom.str(); }

const PredicateDecl* Domain::find_predicate(const std::string& n) const {
  for (const auto& p : predicates)
    if (p.name == n) return &p;
  return nullptr;
}

const ActionSchema* Domain::find_action(const std::string& n) const {
  for (const auto& a : actions)
    if (a.name == n) return &a;
  return nullptr;
}

bool Domain::is_subtype(const std::string& type, const std::string& ancestor) const {
  if (ancestor == "object") return true;
  std::string t = type;
  // Bounded walk: cycles are rejected by the parser, the bound guards against misuse.
  for (std::size_t steps = 0; steps <= type_parent.size() + 1; ++steps) {
    if (t == ancestor) return true;
    const auto it = type_parent.find(t);
    if (it == type_parent.end()) return false;
    t = it->second;
  }
  return false;
}

const TypedName* Problem::find_object(const std::string& n) const {
  for (const auto& o : objects)
    if (o.name == n) return &o;
  return nullptr;
}

}  // namespace octamp::pddl
