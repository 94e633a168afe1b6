#include "core/planning/normalizer.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/pddl/pddl_error.hpp"

namespace octamp::planning {

namespace {

using pddl::Condition;
using Kind = pddl::Condition::Kind;

constexpr std::size_t kMaxDisjuncts = 100000;
constexpr std::size_t kMaxBindings = 2000000;

bool is_variable(const std::string& s) { return !s.empty() && s[0] == '?'; }

Condition constant(bool value) {
  Condition c;
  c.kind = value ? Kind::And : Kind::Or;  // the empty conjunction is true, the empty disjunction false
  return c;
}
bool is_true(const Condition& c) { return c.kind == Kind::And && c.parts.empty(); }
bool is_false(const Condition& c) { return c.kind == Kind::Or && c.parts.empty(); }

/// Negation normal form: `imply` rewritten, negations only directly above atoms.
Condition nnf(const Condition& c, bool negated) {
  switch (c.kind) {
    case Kind::Atom: return negated ? Condition::negation(c) : c;
    case Kind::Not: return nnf(c.parts.front(), !negated);
    case Kind::Imply: {  // a -> b  ==  (not a) or b
      Condition out;
      out.kind = negated ? Kind::And : Kind::Or;
      out.where = c.where;
      out.parts.push_back(nnf(c.parts[0], !negated));
      out.parts.push_back(nnf(c.parts[1], negated));
      return out;
    }
    case Kind::And:
    case Kind::Or: {
      Condition out;
      out.kind = (c.kind == Kind::And) != negated ? Kind::And : Kind::Or;
      out.where = c.where;
      for (const auto& p : c.parts) out.parts.push_back(nnf(p, negated));
      return out;
    }
    case Kind::Exists:
    case Kind::Forall: {
      Condition out;
      out.kind = (c.kind == Kind::Exists) != negated ? Kind::Exists : Kind::Forall;
      out.where = c.where;
      out.vars = c.vars;
      out.parts.push_back(nnf(c.parts.front(), negated));
      return out;
    }
  }
  return c;
}

/// A conjunction of literals with the existential variables it introduced.
struct Disjunct {
  std::vector<pddl::TypedName> vars;
  std::vector<pddl::Literal> literals;
};

class Normalizer {
 public:
  Normalizer(const pddl::Domain& d, const pddl::Problem& p) : d_(d), p_(p) {}

  NormalTask run() {
    NormalTask out;
    out.actions.reserve(d_.actions.size());
    for (const auto& a : d_.actions) {
      std::vector<NormalEffect> effects;
      effects.reserve(a.effects.size());
      for (const auto& e : a.effects) {
        if (e.condition.is_empty()) {
          effects.push_back({&e, {}, {}, false});
          continue;
        }
        std::vector<pddl::TypedName> scope = a.params;
        scope.insert(scope.end(), e.vars.begin(), e.vars.end());
        for (auto& dj : to_dnf(e.condition, false, a.where, "an effect condition of '" + a.name + "'", scope)) {
          NormalEffect ne{&e, e.vars, std::move(dj.literals), true};
          ne.vars.insert(ne.vars.end(), dj.vars.begin(), dj.vars.end());
          effects.push_back(std::move(ne));
        }
      }
      // STRIPS: the grounder reads the precondition as written (it decides ground statics itself)
      if (a.precondition.is_conjunction_of_literals() || a.precondition.is_empty()) {
        out.actions.push_back({&a, {}, {}, true, std::move(effects)});
        continue;
      }
      auto disjuncts =
          to_dnf(a.precondition, /*expand_exists=*/false, a.where, "the precondition of '" + a.name + "'", a.params);
      for (std::size_t k = 0; k < disjuncts.size(); ++k) {
        auto& dj = disjuncts[k];
        const bool last = k + 1 == disjuncts.size();
        NormalAction na{&a, {}, std::move(dj.literals), false, last ? std::move(effects) : effects};
        if (!dj.vars.empty()) {
          na.params = a.params;
          na.params.insert(na.params.end(), dj.vars.begin(), dj.vars.end());
        }
        out.actions.push_back(std::move(na));
      }
    }
    for (const auto& ax : d_.axioms) add_axiom(ax.head, ax.params, ax.body, ax.where, out);
    for (auto& dj : to_dnf(p_.goal, /*expand_exists=*/true, p_.goal.where, "the goal", {}))
      out.goal.push_back(std::move(dj.literals));
    // rules for the universal conditions compiled away (their bodies may add more)
    while (!pending_.empty()) {
      Pending next = std::move(pending_.back());
      pending_.pop_back();
      add_axiom(next.head, next.params, next.body, next.where, out);
    }
    out.new_predicates = std::move(new_predicates_);
    return out;
  }

  void add_axiom(const pddl::Atom& head, const std::vector<pddl::TypedName>& params, const Condition& body,
                 const pddl::SourceLocation& where, NormalTask& out) {
    for (auto& dj : to_dnf(body, false, where, "the rule of '" + head.predicate + "'", params)) {
      NormalAxiom na{head, params, std::move(dj.literals), where};
      na.params.insert(na.params.end(), dj.vars.begin(), dj.vars.end());
      out.axioms.push_back(std::move(na));
    }
  }

 private:
  std::vector<Disjunct> to_dnf(const Condition& c, bool expand_exists, const pddl::SourceLocation& where,
                               const std::string& what, std::vector<pddl::TypedName> scope) {
    // STRIPS fast path: a conjunction of literals needs none of the rewriting below (the
    // grounder decides its static and equality literals itself)
    if (auto lits = c.as_literals()) return {Disjunct{{}, std::move(*lits)}};
    std::map<std::string, std::string> subst;
    const Condition e = expand(compile_universals(nnf(c, false), scope), subst, expand_exists);
    std::vector<Disjunct> out = dnf(e, where, what);
    return out;
  }

  /// A rule still to be normalised: the derived predicate of a compiled universal condition.
  struct Pending {
    pddl::Atom head;
    std::vector<pddl::TypedName> params;
    Condition body;
    pddl::SourceLocation where;
  };

  static bool has_disjunction(const Condition& c) {
    if (c.kind == Kind::Or || c.kind == Kind::Exists) return true;
    return std::any_of(c.parts.begin(), c.parts.end(), [](const Condition& p) { return has_disjunction(p); });
  }

  static void variables_of(const Condition& c, std::vector<std::string>& out) {
    if (c.kind == Kind::Atom) {
      for (const auto& x : c.atom.args)
        if (is_variable(x) && std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
    }
    for (const auto& p : c.parts) variables_of(p, out);
  }

  /// Replaces each (forall vars phi) whose phi holds a disjunction or an existential (in
  /// negation normal form) by (not (new-axiom@k free...)), with the rule
  /// new-axiom@k(free...) <- (exists vars (not phi)) queued; `scope` types the free variables.
  Condition compile_universals(const Condition& c, std::vector<pddl::TypedName>& scope) {
    if (c.kind == Kind::Atom || c.kind == Kind::Not) return c;
    Condition out = c;
    const std::size_t depth = scope.size();
    if (c.kind == Kind::Exists || c.kind == Kind::Forall) scope.insert(scope.end(), c.vars.begin(), c.vars.end());
    for (auto& p : out.parts) p = compile_universals(p, scope);
    scope.resize(depth);
    if (c.kind != Kind::Forall || !has_disjunction(out.parts.front())) return out;
    std::vector<std::string> used;
    variables_of(out.parts.front(), used);
    pddl::PredicateDecl decl{"new-axiom@" + std::to_string(new_predicates_.size()), {}, c.where};
    for (const auto& v : used) {
      if (std::any_of(c.vars.begin(), c.vars.end(), [&](const pddl::TypedName& q) { return q.name == v; })) continue;
      const auto it = std::find_if(scope.rbegin(), scope.rend(), [&](const pddl::TypedName& t) { return t.name == v; });
      if (it != scope.rend()) decl.params.push_back(*it);  // else bound inside the body
    }
    pddl::Atom head{decl.name, {}, c.where};
    for (const auto& prm : decl.params) head.args.push_back(prm.name);
    Condition body;
    body.kind = Kind::Exists;
    body.where = c.where;
    body.vars = c.vars;
    body.parts.push_back(nnf(out.parts.front(), true));
    ensure_fluents();
    fluent_.insert(decl.name);
    pending_.push_back({head, decl.params, std::move(body), c.where});
    new_predicates_.push_back(std::move(decl));
    return Condition::negation(Condition::of_atom(std::move(head)));
  }

  void ensure_fluents() {
    if (fluents_known_) return;
    fluents_known_ = true;
    for (const auto& a : d_.actions)
      for (const auto& e : a.effects) fluent_.insert(e.literal.atom.predicate);
    for (const auto& ax : d_.axioms) fluent_.insert(ax.head.predicate);  // decided by rules, not by :init
  }

  /// 1 / 0 when `a` is ground and decided (equality, static predicate), -1 otherwise.
  [[nodiscard]] int decide(const pddl::Atom& a) {
    for (const auto& x : a.args)
      if (is_variable(x)) return a.is_equality() && a.args[0] == a.args[1] ? 1 : -1;
    if (a.is_equality()) return a.args[0] == a.args[1] ? 1 : 0;
    ensure_fluents();
    if (fluent_.count(a.predicate)) return -1;
    if (init_.empty())  // built on first use: STRIPS tasks rarely name a ground static atom
      for (const auto& x : p_.init) init_.insert(x.str());
    return init_.count(a.str()) ? 1 : 0;
  }

  const std::vector<std::string>& objects_of(const std::string& type) {
    auto [it, fresh] = objects_of_type_.try_emplace(type);
    if (fresh) {
      std::unordered_set<std::string> seen;
      for (const auto& o : p_.objects)
        if (d_.is_subtype(o.type, type) && seen.insert(o.name).second) it->second.push_back(o.name);
    }
    return it->second;
  }

  /// Substitutes, expands universal quantifiers (and existential ones when `expand_exists`)
  /// over the objects, renames the remaining existential variables apart and decides what the
  /// initial state decides. Input in negation normal form; output too, with simplified and/or.
  Condition expand(const Condition& c, std::map<std::string, std::string>& subst, bool expand_exists) {
    switch (c.kind) {
      case Kind::Atom:
      case Kind::Not: {
        Condition lit = c;
        pddl::Atom& a = lit.kind == Kind::Atom ? lit.atom : lit.parts.front().atom;
        for (auto& x : a.args) {
          const auto it = subst.find(x);
          if (it != subst.end()) x = it->second;
        }
        const int v = decide(a);
        if (v < 0) return lit;
        return constant((v == 1) != (lit.kind == Kind::Not));
      }
      case Kind::And:
      case Kind::Or: {
        const bool conj = c.kind == Kind::And;
        Condition out;
        out.kind = c.kind;
        out.where = c.where;
        for (const auto& p : c.parts) {
          Condition x = expand(p, subst, expand_exists);
          if (conj ? is_true(x) : is_false(x)) continue;
          if (conj ? is_false(x) : is_true(x)) return constant(!conj);
          if (x.kind == c.kind) {
            for (auto& y : x.parts) out.parts.push_back(std::move(y));
          } else {
            out.parts.push_back(std::move(x));
          }
        }
        if (out.parts.size() == 1) return std::move(out.parts.front());
        return out;
      }
      case Kind::Forall:
      case Kind::Exists: {
        const bool universal = c.kind == Kind::Forall;
        if (!universal && !expand_exists) {
          // rename apart: the variables become parameters next to others of the same name
          std::map<std::string, std::string> inner = subst;
          Condition out;
          out.kind = Kind::Exists;
          out.where = c.where;
          for (const auto& v : c.vars) {
            pddl::TypedName fresh = v;
            fresh.name = v.name + "@" + std::to_string(++renamed_);
            inner[v.name] = fresh.name;
            out.vars.push_back(std::move(fresh));
          }
          out.parts.push_back(expand(c.parts.front(), inner, expand_exists));
          if (is_false(out.parts.front()) || is_true(out.parts.front())) {
            // true/false do not depend on the variables, but an empty type makes exists false
            for (const auto& v : c.vars)
              if (objects_of(v.type).empty()) return constant(false);
            return std::move(out.parts.front());
          }
          return out;
        }
        // one conjunct (disjunct) per binding of the variables to objects of their types
        Condition out;
        out.kind = universal ? Kind::And : Kind::Or;
        out.where = c.where;
        std::map<std::string, std::string> inner = subst;
        if (!bind_all(c, 0, inner, expand_exists, out)) return constant(!universal);
        if (out.parts.size() == 1) return std::move(out.parts.front());
        return out;
      }
      case Kind::Imply: break;  // rewritten by nnf
    }
    throw std::logic_error("expand: not in negation normal form");
  }

  /// Adds the body of quantifier `q` under every binding of its variables from `k` on to
  /// `out`; false when one of them decides `out` (a false conjunct or a true disjunct).
  bool bind_all(const Condition& q, std::size_t k, std::map<std::string, std::string>& subst, bool expand_exists,
                Condition& out) {
    const bool conj = out.kind == Kind::And;
    if (k == q.vars.size()) {
      Condition x = expand(q.parts.front(), subst, expand_exists);
      if (conj ? is_true(x) : is_false(x)) return true;
      if (conj ? is_false(x) : is_true(x)) return false;
      if (x.kind == out.kind) {
        for (auto& y : x.parts) out.parts.push_back(std::move(y));
      } else {
        out.parts.push_back(std::move(x));
      }
      return true;
    }
    const std::string& var = q.vars[k].name;
    for (const auto& o : objects_of(q.vars[k].type)) {
      if (++bindings_ > kMaxBindings)
        throw pddl::PddlError(q.where, "quantifiers expand to more than " + std::to_string(kMaxBindings) +
                                           " bindings over the problem's objects (too large to compile)");
      subst[var] = o;
      if (!bind_all(q, k + 1, subst, expand_exists, out)) return false;
    }
    return true;
  }

  /// Disjunctive normal form of an expanded formula; existential variables go to the disjunct.
  std::vector<Disjunct> dnf(const Condition& c, const pddl::SourceLocation& where, const std::string& what) {
    switch (c.kind) {
      case Kind::Atom: return {Disjunct{{}, {{c.atom, false}}}};
      case Kind::Not: return {Disjunct{{}, {{c.parts.front().atom, true}}}};
      case Kind::Or: {
        std::vector<Disjunct> out;
        for (const auto& p : c.parts) {
          auto x = dnf(p, where, what);
          for (auto& y : x) out.push_back(std::move(y));
          check_size(out.size(), where, what);
        }
        return out;
      }
      case Kind::And: {
        std::vector<Disjunct> out(1);
        for (const auto& p : c.parts) {
          const auto x = dnf(p, where, what);
          check_size(out.size() * x.size(), where, what);
          std::vector<Disjunct> next;
          next.reserve(out.size() * x.size());
          for (const auto& a : out) {
            for (const auto& b : x) {
              Disjunct both = a;
              both.vars.insert(both.vars.end(), b.vars.begin(), b.vars.end());
              both.literals.insert(both.literals.end(), b.literals.begin(), b.literals.end());
              next.push_back(std::move(both));
            }
          }
          out = std::move(next);
        }
        return out;
      }
      case Kind::Exists: {
        auto out = dnf(c.parts.front(), where, what);
        for (auto& x : out) x.vars.insert(x.vars.begin(), c.vars.begin(), c.vars.end());
        return out;
      }
      case Kind::Forall:
      case Kind::Imply: break;
    }
    throw std::logic_error("dnf: not expanded");
  }

  static void check_size(std::size_t n, const pddl::SourceLocation& where, const std::string& what) {
    if (n > kMaxDisjuncts)
      throw pddl::PddlError(where, what + " has more than " + std::to_string(kMaxDisjuncts) +
                                       " disjuncts in disjunctive normal form (too large to split into actions)");
  }

  const pddl::Domain& d_;
  const pddl::Problem& p_;
  std::unordered_set<std::string> fluent_;  ///< predicates an effect or a rule changes; built on first use
  bool fluents_known_ = false;
  std::unordered_set<std::string> init_;
  std::unordered_map<std::string, std::vector<std::string>> objects_of_type_;
  int renamed_ = 0;
  std::vector<Pending> pending_;
  std::vector<pddl::PredicateDecl> new_predicates_;
  std::size_t bindings_ = 0;  // quantifier bindings expanded so far, bounded by kMaxBindings
};

}  // namespace

NormalTask normalize(const pddl::Domain& domain, const pddl::Problem& problem) {
  return Normalizer(domain, problem).run();
}

}  // namespace octamp::planning
