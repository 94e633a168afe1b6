#pragma once
// ADL -> the conjunctive form the grounder reads, in the spirit of Fast Downward's translator
// (normalize.py): `imply` is rewritten and negations are pushed to the atoms; universal
// quantifiers are expanded over the objects of their type (the objects are finite and known);
// ground atoms of static predicates and equalities are decided on the way; existential
// quantifiers of a precondition become extra parameters, those of an effect condition extra
// effect variables, those of the goal a disjunction over the objects; disjunctions are moved
// to the top, and an action whose precondition has several disjuncts becomes one normal
// action per disjunct. A universal condition whose body holds a disjunction or an existential
// becomes a new derived predicate instead of being expanded. Conditional effects stay
// conditional effects.

#include <vector>

#include "core/pddl/ast.hpp"

namespace octamp::planning {

/// One literal effect (`source->literal`) over an action's parameters and the variables
/// `vars`, happening when the conjunction `condition` holds (always, when it is empty). A
/// simple effect keeps `vars` and `condition` empty and refers to what the domain wrote.
struct NormalEffect {
  const pddl::Effect* source = nullptr;
  std::vector<pddl::TypedName> vars;  ///< set (own_vars) when the condition added variables
  std::vector<pddl::Literal> condition;
  bool own_vars = false;
  [[nodiscard]] const pddl::Literal& literal() const { return source->literal; }
  [[nodiscard]] const std::vector<pddl::TypedName>& variables() const { return own_vars ? vars : source->vars; }
};

/// An action with a conjunctive precondition. Its parameters start with those of `schema`
/// (what a plan step names), followed by variables of moved-out existentials. When
/// the schema's precondition is already a conjunction of literals, `precondition` is empty
/// and `verbatim` set: the grounder reads the schema's own, without a copy.
struct NormalAction {
  const pddl::ActionSchema* schema = nullptr;
  std::vector<pddl::TypedName> params;  ///< empty when the schema's own are all (see parameters())
  std::vector<pddl::Literal> precondition;
  bool verbatim = false;
  std::vector<NormalEffect> effects;

  [[nodiscard]] const std::vector<pddl::TypedName>& parameters() const {
    return params.empty() ? schema->params : params;
  }
  /// Calls f(atom, negated) for each precondition literal.
  template <typename F>
  void for_each_precondition(F&& f) const {
    if (verbatim) {
      schema->precondition.for_each_literal(f);
    } else {
      for (const auto& l : precondition) f(l.atom, l.negated);
    }
  }
};

/// One rule of a derived predicate with a conjunctive body: `head` (its arguments are the
/// first of `params`, the rest are moved-out existentials) holds when the body does. Rules
/// come from the domain's axioms and from universal conditions the normaliser compiled away.
struct NormalAxiom {
  pddl::Atom head;
  std::vector<pddl::TypedName> params;
  std::vector<pddl::Literal> body;
  pddl::SourceLocation where;
};

/// A normalised task: actions, axioms (one per disjunct of a rule's body), and the goal as
/// a disjunction of conjunctions of ground literals (no disjunct: the goal is false; one
/// empty disjunct: it is true).
struct NormalTask {
  std::vector<NormalAction> actions;
  std::vector<NormalAxiom> axioms;
  /// derived predicates introduced for universal conditions: (forall x phi) with a
  /// disjunction or an existential inside becomes (not (new-axiom@k free...)), derived by
  /// (exists x (not phi)), as Fast Downward's translator does; expanding it over the
  /// objects instead would multiply out into exponentially many disjuncts
  std::vector<pddl::PredicateDecl> new_predicates;
  std::vector<std::vector<pddl::Literal>> goal;
};

/// Normalises `domain`'s actions and `problem`'s goal. Static predicates are those no effect
/// mentions; their ground atoms are decided by the initial state.
/// @throws pddl::PddlError (at the action, the goal or the quantifier) when a disjunctive
/// normal form would have more than 100,000 disjuncts or quantifiers more than 2,000,000
/// bindings.
[[nodiscard]] NormalTask normalize(const pddl::Domain& domain, const pddl::Problem& problem);

}  // namespace octamp::planning
