#pragma once
// The lifted PDDL model (STRIPS with typing, negative preconditions, equality, constants):
// what the parser produces and the grounder and validator read. Names are lower-case.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/pddl/source_location.hpp"

namespace octamp::pddl {

/// A typed name: a parameter (?x - box), an object or a constant.
struct TypedName {
  std::string name;
  std::string type = "object";
  SourceLocation where;
};

/// An atom whose arguments are variables (?x) or object names.
struct Atom {
  std::string predicate;  ///< "=" for equality
  std::vector<std::string> args;
  SourceLocation where;

  [[nodiscard]] bool is_equality() const { return predicate == "="; }
  [[nodiscard]] std::string str() const;
  friend bool operator==(const Atom& a, const Atom& b) { return a.predicate == b.predicate && a.args == b.args; }
};

/// A possibly negated atom.
struct Literal {
  Atom atom;
  bool negated = false;
  [[nodiscard]] std::string str() const;
};

/// A predicate declaration.
struct PredicateDecl {
  std::string name;
  std::vector<TypedName> params;
  SourceLocation where;
};

/// A lifted action schema (an operator).
struct ActionSchema {
  std::string name;
  std::vector<TypedName> params;
  std::vector<Literal> precondition;  ///< conjunction
  std::vector<Atom> add;
  std::vector<Atom> del;
  SourceLocation where;
};

/// A parsed and checked domain.
struct Domain {
  std::string name;
  std::string file;
  std::vector<std::string> requirements;
  std::map<std::string, std::string> type_parent;  ///< every declared type -> its parent ("object" is the root)
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<ActionSchema> actions;

  [[nodiscard]] const PredicateDecl* find_predicate(const std::string& name) const;
  [[nodiscard]] const ActionSchema* find_action(const std::string& name) const;
  /// True when `type` equals `ancestor` or derives from it.
  [[nodiscard]] bool is_subtype(const std::string& type, const std::string& ancestor) const;
};

/// A parsed and checked problem, bound to its domain.
struct Problem {
  std::string name;
  std::string domain_name;
  std::string file;
  std::vector<TypedName> objects;  ///< problem objects followed by the domain's constants
  std::vector<Atom> init;          ///< ground atoms
  std::vector<Literal> goal;       ///< conjunction of ground literals

  [[nodiscard]] const TypedName* find_object(const std::string& name) const;
};

}  // namespace octamp::pddl
