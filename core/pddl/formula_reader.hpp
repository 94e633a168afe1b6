#pragma once
// Conditions and effects, as action bodies, derived-predicate rules and the goal write them,
// read against a domain: names, arities, types and requirements are checked where they are
// met. Internal to the readers; parser.hpp is the API.

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/pddl/ast.hpp"
#include "core/pddl/reader.hpp"
#include "core/pddl/requirements.hpp"

namespace octamp::pddl::detail {

/// Variables in scope (innermost last) and the objects a name may denote.
struct Scope {
  std::vector<std::pair<std::string, std::string>> vars;  ///< variable -> type
  const std::map<std::string, std::string>* objects = nullptr;
  std::string unbound_prefix = "unknown variable";  ///< how messages introduce an unbound variable
  std::string unbound_suffix = " (not a parameter or quantified variable)";

  [[nodiscard]] const std::string* type_of(const std::string& arg) const {
    if (is_variable(arg)) {
      for (auto it = vars.rbegin(); it != vars.rend(); ++it)
        if (it->first == arg) return &it->second;
      return nullptr;
    }
    const auto it = objects->find(arg);
    return it == objects->end() ? nullptr : &it->second;
  }
};

/// Semantic checks of atoms and terms against the domain.
class Checker {
 public:
  Checker(const Domain& d, RequirementUse& requirements) : d_(d), requirements_(requirements) {}

  /// A predicate's atom or an equality in `where`: known names, arity, argument types.
  void check_atom(const Atom& a, const Scope& scope, const std::string& where) const;
  /// A cost function's term: known function, arity, argument types.
  void check_function_term(const Atom& a, const Scope& scope) const;

 private:
  void check_arguments(const Atom& a, const PredicateDecl& p, const char* kind, const Scope& scope) const;
  [[nodiscard]] std::string check_arg(const Atom& a, const std::string& arg, const Scope& scope) const;

  const Domain& d_;
  RequirementUse& requirements_;  // not const: a use may add a warning
};

/// @throws PddlError when the type of `n` (or a member of its `either` type) is not declared.
void check_type_known(const Domain& d, const TypedName& n);

/// Reads conditions and effects against a domain, checking names, types and requirements.
class FormulaReader {
 public:
  FormulaReader(Cursor& c, const Domain& d, Scope& scope, RequirementUse& requirements)
      : c_(c), d_(d), scope_(scope), requirements_(requirements), check_(d, requirements) {}

  /// A condition: (and ...), (or ...), (not ...), (imply a b), (exists (vars) c),
  /// (forall (vars) c), an atom or (); `what` names the context in messages.
  Condition condition(const std::string& what);

  /// An effect, flattened into literal effects (with their forall variables and when
  /// conditions) and cost terms.
  void effect(const std::string& what, std::vector<Effect>& out, std::vector<CostTerm>& cost);

 private:
  void need(std::string_view requirement, std::string_view what_used, const SourceLocation& at,
            const std::string& where);
  std::vector<TypedName> quantified_variables(const std::string& what);
  void effect_into(const std::string& what, const std::vector<TypedName>& vars, const Condition& when,
                   std::vector<Effect>& out, std::vector<CostTerm>& cost);
  void literal_effect(Atom a, bool negated, const std::vector<TypedName>& vars, const Condition& when,
                      const std::string& what, std::vector<Effect>& out) const;
  CostTerm cost_increase(const std::string& what, const std::vector<TypedName>& vars, const Condition& when,
                         const SourceLocation& at);

  Cursor& c_;
  const Domain& d_;
  Scope& scope_;
  RequirementUse& requirements_;
  Checker check_;
};

}  // namespace octamp::pddl::detail
