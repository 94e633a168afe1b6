#pragma once
// The lifted PDDL model: what the parser produces and the normaliser, grounder and validator
// read. Covers STRIPS with typing (including `either` types and types with several parents),
// negative preconditions, equality, constants, ADL conditions (and, or, not, imply, exists,
// forall), conditional and universally quantified effects, action costs and derived
// predicates. Names are lower-case.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/pddl/source_location.hpp"

namespace octamp::pddl {

/// A typed name: a parameter (?x - box), a quantified variable, an object or a constant.
/// An `either` type is kept as its canonical name "(either a b)" (members sorted, unique).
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

/// A formula of preconditions, goals and effect conditions, as written (not normalised).
/// An `And` without parts is the empty condition, which always holds.
struct Condition {
  enum class Kind { And, Or, Not, Imply, Exists, Forall, Atom };
  Kind kind = Kind::And;
  Atom atom;                     ///< Kind::Atom
  std::vector<Condition> parts;  ///< Not: 1, Imply: 2 (if, then), And/Or: any, quantifiers: 1 (body)
  std::vector<TypedName> vars;   ///< the quantified variables of Exists and Forall
  SourceLocation where;

  [[nodiscard]] static Condition of_atom(Atom a);
  [[nodiscard]] static Condition negation(Condition c);
  [[nodiscard]] bool is_empty() const { return kind == Kind::And && parts.empty(); }
  /// The literals when the condition is a conjunction of (possibly negated) atoms, else nullopt.
  [[nodiscard]] std::optional<std::vector<Literal>> as_literals() const;
  /// True when the condition is a (nested) conjunction of (possibly negated) atoms.
  [[nodiscard]] bool is_conjunction_of_literals() const;
  /// Calls f(atom, negated) for each literal of a conjunction of literals, in order, without
  /// copying; @pre is_conjunction_of_literals().
  template <typename F>
  void for_each_literal(F&& f) const {
    if (kind == Kind::Atom) {
      f(atom, false);
    } else if (kind == Kind::Not) {
      f(parts.front().atom, true);
    } else {
      for (const auto& p : parts) p.for_each_literal(f);
    }
  }
  [[nodiscard]] std::string str() const;
};

/// One term of an action's cost: a number, or a function of the action's arguments whose
/// values the problem's :init gives, as in `(increase (total-cost) (road-length ?a ?b))`.
struct CostTerm {
  std::optional<int> number;  ///< set for a number, else `function` names the term
  Atom function;
  SourceLocation where;
};

/// One literal effect with the variables it is quantified over (forall, outermost first)
/// and the condition under which it happens (when); nested forall/when are flattened into it.
struct Effect {
  std::vector<TypedName> vars;
  Condition condition;  ///< empty when unconditional
  Literal literal;
  [[nodiscard]] bool is_simple() const { return vars.empty() && condition.is_empty(); }
};

/// A predicate or function declaration.
struct PredicateDecl {
  std::string name;
  std::vector<TypedName> params;
  SourceLocation where;
};

/// A lifted action schema (an operator).
struct ActionSchema {
  std::string name;
  std::vector<TypedName> params;
  Condition precondition;       ///< empty when the action has none
  std::vector<Effect> effects;  ///< in the order written
  std::vector<CostTerm> cost;   ///< the amounts of its (increase (total-cost) ...) effects, summed
  SourceLocation where;
};

/// A derived predicate's rule (an axiom): `head` holds whenever `body` does. The head's
/// arguments are its variables, typed as `params`; the body is evaluated under negation as
/// failure, in strata (a derived predicate may depend negatively only on lower strata).
struct Axiom {
  Atom head;
  std::vector<TypedName> params;
  Condition body;
  SourceLocation where;
};

/// A construct that was read although its file does not declare the requirement it needs.
/// Fast Downward reads such files without a word; octamp reads them too and says
/// which declaration is missing, once per requirement and file, at its first use.
struct PddlWarning {
  SourceLocation where;     ///< the first use of the construct
  std::string requirement;  ///< the one to declare, e.g. ":universal-preconditions"
  std::string cause;        ///< the message without the location prefix
  /// "file:line:col: warning: cause", as PddlError writes "file:line:col: error: cause".
  [[nodiscard]] std::string str() const { return where.str() + ": warning: " + cause; }
};

/// Each warning's str(), in order (what PddlError::earlier_warnings holds).
[[nodiscard]] std::vector<std::string> warning_texts(const std::vector<PddlWarning>& warnings);

/// A parsed and checked domain.
struct Domain {
  std::string name;
  std::string file;
  std::vector<std::string> requirements;  ///< as declared, with the ones they imply (:adl -> its parts)
  /// every declared type -> its parents ("object" is the root); a type declared in several
  /// groups of (:types ...) has every parent it was given, as in Fast Downward
  std::map<std::string, std::vector<std::string>> type_parents;
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<PredicateDecl> functions;  ///< (:functions ...), e.g. (total-cost), (road-length ?a ?b)
  std::vector<ActionSchema> actions;
  std::vector<Axiom> axioms;  ///< (:derived ...) rules; their heads' predicates are the derived ones
  /// supported constructs used without their requirement, in the order met; empty for a
  /// domain that declares what it uses
  std::vector<PddlWarning> warnings;

  [[nodiscard]] const PredicateDecl* find_predicate(const std::string& name) const;
  /// True when some axiom derives predicate `name` (it is then never an effect or in :init).
  [[nodiscard]] bool is_derived(const std::string& name) const;
  [[nodiscard]] const PredicateDecl* find_function(const std::string& name) const;
  [[nodiscard]] const ActionSchema* find_action(const std::string& name) const;
  /// True when `type` equals `ancestor` or derives from it. An `either` ancestor admits the
  /// subtypes of any member; an object declared with an `either` type belongs to every member.
  [[nodiscard]] bool is_subtype(const std::string& type, const std::string& ancestor) const;
};

/// A parsed and checked problem, bound to its domain.
struct Problem {
  std::string name;
  std::string domain_name;
  std::string file;
  std::vector<TypedName> objects;  ///< problem objects followed by the domain's constants
  std::vector<Atom> init;          ///< ground atoms
  Condition goal;                  ///< a ground formula (quantifiers range over the objects)
  /// values of the cost functions given in :init, by ground term "(road-length a b)"
  std::map<std::string, int> function_values;
  /// (:metric minimize (total-cost)) was given: actions cost what their increases say (0 when
  /// they have none). Without it every action costs 1, as in Fast Downward.
  bool minimize_total_cost = false;
  /// as Domain::warnings, for this file; a requirement already reported for the domain is not
  /// reported again (declaring it in the domain is the one fix)
  std::vector<PddlWarning> warnings;

  [[nodiscard]] const TypedName* find_object(const std::string& name) const;
};

/// Splits the canonical name "(either a b)" into its members; any other type is its own member.
[[nodiscard]] std::vector<std::string> either_members(const std::string& type);

}  // namespace octamp::pddl
