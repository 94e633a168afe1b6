// The PDDL parser accepts the project's domains and rejects broken input with a located,
// specific message; a supported construct whose requirement is not declared is read, with a
// located warning (as Fast Downward reads it).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/planning/planner.hpp"

using octamp::pddl::Domain;
using octamp::pddl::parse_domain;
using octamp::pddl::parse_problem;
using octamp::pddl::PddlError;

namespace {

const std::string kDir = OCTAMP_SOURCE_DIR;

const char* kMiniDomain = R"((define (domain mini)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types box place - object)
  (:constants air - place)
  (:predicates (on ?x - place ?y - box) (free ?x - place))
  (:action put
    :parameters (?b - box ?p - place)
    :precondition (and (free ?p) (not (on ?p ?b)) (not (= ?p air)))
    :effect (and (on ?p ?b) (not (free ?p)))))
)";

Domain mini() { return parse_domain(kMiniDomain, "mini.pddl"); }

/// Expects parsing to throw with `cause` in the message and the given line (0 = any).
template <typename F>
void expect_error(F&& f, const std::string& cause, int line = 0, int column = 0) {
  try {
    f();
    FAIL() << "expected a PddlError containing '" << cause << "'";
  } catch (const PddlError& e) {
    EXPECT_NE(std::string(e.what()).find(cause), std::string::npos) << "message was: " << e.what();
    if (line > 0) {
      EXPECT_EQ(e.where().line, line) << e.what();
    }
    if (column > 0) {
      EXPECT_EQ(e.where().column, column) << e.what();
    }
  }
}

void bad_domain(const std::string& text, const std::string& cause, int line = 0, int column = 0) {
  expect_error([&] { (void)parse_domain(text, "bad.pddl"); }, cause, line, column);
}

void bad_problem(const std::string& text, const std::string& cause, int line = 0) {
  const Domain d = mini();
  expect_error([&] { (void)parse_problem(text, "badp.pddl", d); }, cause, line);
}

/// Expects `warnings` to be exactly one, in `file` at `line`, naming `requirement`, with `cause`
/// in its text (read what Fast Downward reads, say what to declare).
void expect_one_warning(const std::vector<octamp::pddl::PddlWarning>& warnings, const std::string& file,
                        const std::string& requirement, const std::string& cause, int line) {
  std::string all;
  for (const auto& w : warnings) all += "\n  " + w.str();
  ASSERT_EQ(warnings.size(), 1U) << "warnings:" << all;
  const auto& w = warnings.front();
  EXPECT_EQ(w.requirement, requirement) << w.str();
  EXPECT_EQ(w.where.file(), file) << w.str();
  EXPECT_EQ(w.where.line, line) << w.str();
  const std::string text = w.str();
  EXPECT_EQ(text.rfind(file + ":" + std::to_string(line) + ":", 0), 0U) << text;
  EXPECT_NE(text.find(": warning: " + cause), std::string::npos) << text;
  EXPECT_NE(text.find(" without declaring " + requirement + " (accepted, as Fast Downward does)"), std::string::npos)
      << text;
}

/// A domain that uses a supported construct without declaring its requirement is read, with
/// one warning at `line` (as "bad.pddl", the name bad_domain gives).
Domain accepted_domain(const std::string& text, const std::string& requirement, const std::string& cause, int line) {
  Domain d = parse_domain(text, "bad.pddl");
  expect_one_warning(d.warnings, "bad.pddl", requirement, cause, line);
  return d;
}

}  // namespace

TEST(PddlParser, AcceptsTheProjectDomains) {
  for (const std::string task : {"stacking", "pouring"}) {
    const Domain d = octamp::pddl::load_domain(kDir + "/scenarios/" + task + "/domain.pddl");
    EXPECT_EQ(d.name, task);
    EXPECT_TRUE(d.find_action("pick-top"));
    EXPECT_TRUE(d.find_predicate("on"));
    const auto p = octamp::pddl::load_problem(kDir + "/scenarios/" + task + "/problems/table2.pddl", d);
    EXPECT_FALSE(p.goal.is_empty());
  }
}

TEST(PddlParser, NamesAreCaseInsensitiveAndCommentsIgnored) {
  const Domain d = parse_domain(R"(; leading comment
(DEFINE (Domain MINI) ; trailing comment
  (:REQUIREMENTS :STRIPS)
  (:predicates (P ?X))
  (:action A :parameters (?X) :precondition (P ?x) :effect (NOT (p ?x)))))",
                                "case.pddl");
  EXPECT_EQ(d.name, "mini");
  ASSERT_TRUE(d.find_action("a"));
  ASSERT_EQ(d.find_action("a")->effects.size(), 1U);
  EXPECT_TRUE(d.find_action("a")->effects[0].literal.negated);
}

TEST(PddlParser, ParsesTypesConstantsAndLiterals) {
  const Domain d = mini();
  EXPECT_TRUE(d.is_subtype("box", "object"));
  EXPECT_FALSE(d.is_subtype("box", "place"));
  const auto* put = d.find_action("put");
  ASSERT_TRUE(put);
  const auto pre = put->precondition.as_literals();
  ASSERT_TRUE(pre);
  ASSERT_EQ(pre->size(), 3U);
  EXPECT_TRUE((*pre)[1].negated);
  EXPECT_TRUE((*pre)[2].atom.is_equality());
  ASSERT_EQ(put->effects.size(), 2U);
  EXPECT_FALSE(put->effects[0].literal.negated);
  EXPECT_TRUE(put->effects[1].literal.negated);
  EXPECT_TRUE(put->effects[0].is_simple());
}

TEST(PddlParser, RejectsSyntaxErrorsWithLineAndColumn) {
  bad_domain("(define (domain x)\n  (:predicates (p ?x)\n", "found end of file", 3, 1);
  bad_domain("(define (domain x) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (p ?x) :effect (p ?x))",
             "unexpected end of file: missing ')' to close the domain definition opened at 1:1");
  bad_domain("(define (domian x))", "expected 'domain'", 1, 10);
  bad_domain("(define (domain x) (:predicates (p ?x)) # )", "unexpected character '#'", 1, 41);
  bad_domain("(define (domain x)\n (:predicates (p x)))", "expected a variable (?name)", 2, 18);
  // no (:requirements ...) at all is :strips; an 'or' is still read (warned about below)
  (void)accepted_domain("(define (domain x) (:predicates (p ?x))\n (:action a :parameters (?x) :precondition (or (p ?x) (p ?x)) :effect (p ?x)))",
                        ":disjunctive-preconditions", "'or' used in the precondition of 'a'", 2);
  bad_domain("(define (domain x) (:predicates (p ?x)) (:action a :parameter (?x)))", "expected :parameters, :precondition or :effect");
  bad_domain("(define (domain x) (:predicates (p ?x))) extra", "expected end of file");
  bad_domain("(define (domain x) (:frobnicate))", "expected a domain section");
  bad_domain("(define (domain x) (:predicates (p - t)))", "'-' with no names before it");
}

TEST(PddlParser, RejectsSemanticErrors) {
  const std::string head = "(define (domain x) (:requirements :strips :typing) (:types t)\n (:predicates (p ?a - t) (q ?a ?b))\n";
  bad_domain(head + " (:action a :parameters (?x - t) :precondition (r ?x) :effect (p ?x)))", "unknown predicate 'r'", 3);
  bad_domain(head + " (:action a :parameters (?x - t) :precondition (q ?x) :effect (p ?x)))",
             "predicate 'q' takes 2 argument(s), 1 given", 3);
  bad_domain(head + " (:action a :parameters (?x - t) :precondition (p ?y) :effect (p ?x)))", "unknown variable '?y'", 3);
  bad_domain(head + " (:action a :parameters (?x - u) :precondition (p ?x) :effect (p ?x)))", "unknown type 'u'", 3);
  bad_domain(head + " (:action a :parameters (?x - t ?x - t) :precondition (p ?x) :effect (p ?x)))", "duplicate parameter '?x'", 3);
  bad_domain(head + " (:action a :parameters (?x) :effect (p ?x)) (:action a :parameters (?x) :effect (p ?x)))",
             "duplicate action 'a'", 3);
  bad_domain(head + " (:action a :parameters (?x) :effect (p k)))", "unknown object 'k'", 3);
  bad_domain("(define (domain x) (:predicates (p ?a) (p ?b)))", "duplicate predicate 'p'");
  bad_domain("(define (domain x) (:requirements :typing) (:types a - b b - a))", "derives from itself");
  bad_domain("(define (domain x) (:requirements :strips :fluents))", "unsupported requirement ':fluents'");
  bad_domain("(define (domain x) (:requirements :strips :fluents))", "numeric fluents other than action costs are not supported");
  // undeclared but supported requirements are read, with a warning
  (void)accepted_domain("(define (domain x) (:requirements :strips)\n (:types t))", ":typing", "(:types ...) used", 2);
  (void)accepted_domain("(define (domain x) (:requirements :strips) (:predicates (p ?a))\n (:action a :parameters (?x) :precondition (not (p ?x)) :effect (p ?x)))",
                        ":negative-preconditions", "a negative condition used in the precondition of 'a'", 2);
  (void)accepted_domain("(define (domain x) (:requirements :strips) (:predicates (p ?a))\n (:action a :parameters (?x ?y) :precondition (= ?x ?y) :effect (p ?x)))",
                        ":equality", "'=' used in the precondition of 'a'", 2);
  bad_domain("(define (domain x) (:requirements :strips :typing) (:types t) (:constants c - t c - t))", "duplicate constant 'c'");
  bad_domain("(define (domain x) (:requirements :strips :typing) (:types t u) (:constants c - u) (:predicates (p ?a - t))\n"
             " (:action a :parameters () :precondition (p c) :effect (not (p c))))",
             "expected type 't'", 2);
  bad_domain("(define (domain x) (:predicates (p ?a)) (:predicates (q ?a)))", "duplicate section ':predicates'");
}

TEST(PddlParser, RejectsBrokenProblems) {
  const std::string head = "(define (problem p) (:domain mini) (:objects b1 - box l1 - place)\n";
  bad_problem("(define (problem p) (:domain other) (:goal (free air)))", "problem is for domain 'other' but the domain is 'mini'");
  bad_problem(head + " (:init (free l2)) (:goal (free l1)))", "unknown object 'l2'", 2);
  bad_problem(head + " (:init (fre l1)) (:goal (free l1)))", "unknown predicate 'fre'", 2);
  bad_problem(head + " (:init (free l1 b1)) (:goal (free l1)))", "predicate 'free' takes 1 argument(s), 2 given", 2);
  bad_problem(head + " (:init (on b1 l1)) (:goal (free l1)))", "expected type 'place'", 2);
  bad_problem(head + " (:init (not (free l1))) (:goal (free l1)))", "negative literal in :init", 2);
  bad_problem(head + " (:init (free l1)) (:goal (free ?x)))", "variable '?x' in :goal", 2);
  bad_problem(head + " (:init (free l1)))", "problem has no (:goal ...) section");
  bad_problem("(define (problem p) (:domain mini) (:objects b1 b1 - box) (:goal (free air)))", "duplicate object 'b1'");
  bad_problem("(define (problem p) (:domain mini) (:objects air - box) (:goal (free air)))", "duplicate object 'air'");
  bad_problem("(define (problem p) (:domain mini) (:objects x - crate) (:goal (free air)))", "unknown type 'crate'");
  bad_problem("(define (problem p) (:objects b1 - box) (:goal (free air)))", "problem has no (:domain ...) section");
  bad_problem(head + " (:init (free l1)) (:goal (free l1)) (:goal (free l1)))", "duplicate section ':goal'", 2);
}

TEST(PddlParser, ReportsUnreadableFiles) {
  expect_error([] { (void)octamp::pddl::load_domain("/nonexistent/domain.pddl"); }, "cannot open file");
  try {
    (void)octamp::pddl::load_domain("/nonexistent/domain.pddl");
  } catch (const PddlError& e) {
    EXPECT_EQ(e.where().file(), "/nonexistent/domain.pddl");
  }
}

TEST(PddlParser, UnclosedDefinitionsAndConstantClashesHaveSpecificMessages) {
  // A missing final paren used to read "expected '(' to open a domain section ..., found end of file".
  bad_domain("(define (domain x)\n (:requirements :strips) (:predicates (p))\n (:action a :parameters () :effect (p))",
             "unexpected end of file: missing ')' to close the domain definition opened at 1:1", 3);
  bad_problem("(define (problem p) (:domain mini)\n (:objects b1 - box) (:goal (free air))",
              "missing ')' to close the problem definition opened at 1:1", 2);
  bad_problem("(define (problem p) (:domain mini) (:objects air - box) (:goal (free air)))",
              "duplicate object 'air' (already a constant of domain 'mini' of type 'place', here of type 'box')");
}

// ---------------------------------------------------------------------------------------------
// Quirks Fast Downward accepts, ADL, action costs, and what stays unsupported.

TEST(PddlParser, AQuestionMarkStartsAVariableWithoutASpace) {
  const Domain d = parse_domain(R"((define (domain q) (:requirements :strips)
    (:predicates (at?a) (road?a ?b))
    (:action go :parameters (?a?b) :precondition (and (at?a) (road?a?b)) :effect (at?b))))",
                                "q.pddl");
  const auto* go = d.find_action("go");
  ASSERT_TRUE(go);
  ASSERT_EQ(go->params.size(), 2U);
  EXPECT_EQ(go->params[1].name, "?b");
  EXPECT_EQ(d.find_predicate("road")->params.size(), 2U);
  bad_domain("(define (domain q) (:predicates (p ?)))", "a variable name after '?'");
}

TEST(PddlParser, ATypeDeclaredInSeveralGroupsKeepsEveryParent) {
  const Domain d = parse_domain(R"((define (domain s) (:requirements :typing)
    (:types surface area - object storearea - area area crate - surface area - object)))",
                                "s.pddl");
  EXPECT_TRUE(d.is_subtype("storearea", "surface"));
  EXPECT_TRUE(d.is_subtype("storearea", "area"));
  EXPECT_FALSE(d.is_subtype("surface", "area"));
  EXPECT_EQ(d.type_parents.at("area").size(), 2U);  // object and surface, the repeat merged
  bad_domain("(define (domain s) (:requirements :typing) (:types a - b b - c c - a))", "derives from itself");
}

TEST(PddlParser, EitherTypesForParametersPredicatesConstantsAndObjects) {
  const Domain d = parse_domain(R"((define (domain e) (:requirements :strips :typing)
    (:types cat dog fish) (:constants rex - (either dog))
    (:predicates (fed ?a - (either dog cat)))
    (:action feed :parameters (?a - (either cat dog)) :precondition () :effect (fed ?a))))",
                                "e.pddl");
  EXPECT_EQ(d.find_action("feed")->params[0].type, "(either cat dog)");
  EXPECT_EQ(d.constants[0].type, "dog");  // a one-member either is that type
  EXPECT_TRUE(d.is_subtype("cat", "(either cat dog)"));
  EXPECT_FALSE(d.is_subtype("fish", "(either cat dog)"));
  EXPECT_TRUE(d.is_subtype("(either cat fish)", "cat"));  // an object of an either type is of each member
  const auto p = parse_problem("(define (problem e1) (:domain e) (:objects x - (either fish cat)) (:init) (:goal (fed x)))",
                               "e1.pddl", d);
  EXPECT_EQ(p.objects[0].type, "(either cat fish)");
  expect_error([&] { (void)parse_problem("(define (problem e2) (:domain e) (:objects n - fish) (:goal (fed n)))", "e2.pddl", d); },
               "expected type '(either cat dog)'");
  bad_domain("(define (domain e) (:requirements :typing) (:types a - (either b c)))", "an 'either' type cannot be a parent");
  bad_domain("(define (domain e) (:requirements :typing) (:types a) (:constants k - (either a zebra)))", "unknown type 'zebra'");
}

TEST(PddlParser, AProblemMayListADomainConstantAgainWithItsType) {
  const auto p = parse_problem("(define (problem p) (:domain mini) (:objects air - place b1 - box) (:init) (:goal (free air)))",
                               "p.pddl", mini());
  EXPECT_EQ(std::count_if(p.objects.begin(), p.objects.end(), [](const auto& o) { return o.name == "air"; }), 1);
}

TEST(PddlParser, ReadsAdlConditionsAndEffects) {
  const Domain d = parse_domain(R"((define (domain adl) (:requirements :adl)
    (:types t) (:predicates (p ?x - t) (q ?x - t) (r))
    (:action a :parameters (?x - t)
      :precondition (and (or (p ?x) (imply (r) (q ?x))) (exists (?y - t) (p ?y)) (forall (?y - t) (not (q ?y))))
      :effect (and (r) (forall (?y - t) (when (and (p ?y) (not (r))) (and (q ?y) (not (p ?y)))))))))",
                                "adl.pddl");
  const auto& a = *d.find_action("a");
  EXPECT_FALSE(a.precondition.as_literals());
  ASSERT_EQ(a.precondition.parts.size(), 3U);
  EXPECT_EQ(a.precondition.parts[0].kind, octamp::pddl::Condition::Kind::Or);
  EXPECT_EQ(a.precondition.parts[1].kind, octamp::pddl::Condition::Kind::Exists);
  EXPECT_EQ(a.precondition.parts[2].kind, octamp::pddl::Condition::Kind::Forall);
  ASSERT_EQ(a.effects.size(), 3U);  // (r), and the two literals of the forall-when
  EXPECT_TRUE(a.effects[0].is_simple());
  EXPECT_EQ(a.effects[1].vars.size(), 1U);
  EXPECT_FALSE(a.effects[1].condition.is_empty());
  EXPECT_TRUE(a.effects[2].literal.negated);
}

TEST(PddlParser, AdlPartsWithoutTheirRequirementsAreReadWithAWarning) {
  const std::string head = "(define (domain x) (:requirements :strips :typing) (:types t) (:predicates (p ?a - t))\n";
  (void)accepted_domain(head + " (:action a :parameters (?x - t) :precondition (exists (?y - t) (p ?y)) :effect (p ?x)))",
                        ":existential-preconditions", "'exists' used in the precondition of 'a'", 2);
  (void)accepted_domain(head + " (:action a :parameters (?x - t) :precondition (forall (?y - t) (p ?y)) :effect (p ?x)))",
                        ":universal-preconditions", "'forall' used in the precondition of 'a'", 2);
  (void)accepted_domain(head + " (:action a :parameters (?x - t) :precondition (imply (p ?x) (p ?x)) :effect (p ?x)))",
                        ":disjunctive-preconditions", "'imply' used in the precondition of 'a'", 2);
  (void)accepted_domain(head + " (:action a :parameters (?x - t) :effect (when (p ?x) (p ?x))))", ":conditional-effects",
                        "'when' used in the effect of 'a'", 2);
  (void)accepted_domain(head + " (:action a :parameters (?x - t) :effect (forall (?y - t) (p ?y))))", ":conditional-effects",
                        "'forall' used in the effect of 'a'", 2);
  // one warning per missing requirement, at its first use: one declaration fixes them all
  const Domain twice = accepted_domain(head + " (:action a :parameters (?x - t) :precondition (or (p ?x) (p ?x)) :effect (p ?x))\n"
                                              " (:action b :parameters (?x - t) :precondition (imply (p ?x) (p ?x)) :effect (p ?x)))",
                                       ":disjunctive-preconditions", "'or' used in the precondition of 'a'", 2);
  EXPECT_EQ(twice.actions.size(), 2U);
  bad_domain("(define (domain x) (:requirements :adl) (:types t) (:predicates (p ?a - t))\n"
             " (:action a :parameters (?x - t) :precondition (exists (?y - t) (p ?z)) :effect (p ?x)))",
             "unknown variable '?z' (not a parameter or quantified variable)", 2);
}

TEST(PddlParser, ReadsActionCostsFunctionsAndTheMetric) {
  const Domain d = parse_domain(R"((define (domain c) (:requirements :strips :typing :action-costs)
    (:types place) (:predicates (at ?p - place))
    (:functions (total-cost) - number (len ?a ?b - place) - number)
    (:action go :parameters (?a ?b - place) :precondition (at ?a)
      :effect (and (at ?b) (not (at ?a)) (increase (total-cost) (len ?a ?b)) (increase (total-cost) 2)))))",
                                "c.pddl");
  const auto& go = *d.find_action("go");
  ASSERT_EQ(go.cost.size(), 2U);
  EXPECT_EQ(go.cost[0].function.str(), "(len ?a ?b)");
  EXPECT_EQ(go.cost[1].number, 2);
  EXPECT_EQ(go.effects.size(), 2U);  // the increases are costs, not effects
  const auto p = parse_problem(R"((define (problem c1) (:domain c) (:objects x y - place)
    (:init (at x) (= (len x y) 7) (= (total-cost) 0)) (:goal (at y)) (:metric minimize (total-cost))))",
                               "c1.pddl", d);
  EXPECT_TRUE(p.minimize_total_cost);
  EXPECT_EQ(p.function_values.at("(len x y)"), 7);
  EXPECT_EQ(p.function_values.size(), 2U);
  auto bad_c1 = [&](const std::string& text, const std::string& cause, int line) {
    expect_error([&] { (void)parse_problem(text, "c2.pddl", d); }, cause, line);
  };
  bad_c1("(define (problem c2) (:domain c) (:objects x y - place)\n (:init (= (len x y) 2.5)) (:goal (at y)))",
         "must be a non-negative integer", 2);
  bad_c1("(define (problem c2) (:domain c) (:objects x y - place)\n (:init (= (len x y) -1)) (:goal (at y)))",
         "must be a non-negative integer", 2);
  bad_c1("(define (problem c2) (:domain c) (:objects x - place)\n (:init) (:goal (at x)) (:metric maximize (total-cost)))",
         "metric 'maximize' is not supported", 2);
  bad_c1("(define (problem c2) (:domain c) (:objects x - place)\n (:init (= (width x) 2)) (:goal (at x)))",
         "unknown function 'width'", 2);
}

TEST(PddlParser, NumericFluentsBeyondActionCostsAreRefusedWithFileLineAndRequirement) {
  const std::string head =
      "(define (domain n) (:requirements :strips :typing :action-costs) (:types t) (:predicates (p ?a - t))\n"
      " (:functions (total-cost) - number (fuel ?a - t) - number)\n";
  bad_domain(head + " (:action a :parameters (?x - t) :precondition (>= (fuel ?x) 1) :effect (p ?x)))",
             "bad.pddl:3:49: error: numeric comparison '>=' in the precondition of 'a' is not supported (requirement :numeric-fluents");
  bad_domain(head + " (:action a :parameters (?x - t) :effect (decrease (fuel ?x) 1)))",
             "numeric effect 'decrease' in the effect of 'a' is not supported (requirement :numeric-fluents", 3);
  bad_domain(head + " (:action a :parameters (?x - t) :effect (increase (fuel ?x) 1)))",
             "'increase' of 'fuel' in the effect of 'a' is not supported (numeric fluents, requirement :numeric-fluents", 3);
  // the undeclared :conditional-effects would only be a warning; the conditional cost is refused
  bad_domain(head + " (:action a :parameters (?x - t) :effect (forall (?y - t) (increase (total-cost) 1))))",
             "bad.pddl:3:60: error: a cost inside 'forall' or 'when' in the effect of 'a' is not supported (conditional costs)");
  bad_domain("(define (domain n) (:requirements :numeric-fluents))",
             "bad.pddl:1:35: error: unsupported requirement ':numeric-fluents': numeric fluents other than action costs");
  // unsupported stays an error whether its requirement is declared or not: only supported
  // constructs are read without their declaration
  bad_domain("(define (domain n) (:predicates (p))\n (:functions (fuel))\n (:action a :parameters () :precondition (>= (fuel) 1) :effect (p)))",
             "bad.pddl:3:43: error: numeric comparison '>=' in the precondition of 'a' is not supported (requirement :numeric-fluents");
  (void)accepted_domain("(define (domain n) (:requirements :strips)\n (:functions (total-cost)))", ":action-costs",
                        "(:functions ...) used", 2);
  (void)accepted_domain("(define (domain n) (:requirements :strips) (:predicates (p))\n (:action a :parameters () :effect (increase (total-cost) 1)))",
                        ":action-costs", "'increase' used in the effect of 'a'", 2);
  bad_domain("(define (domain n) (:requirements :durative-actions))", "temporal planning is not supported");
  bad_domain("(define (domain n) (:requirements :strips)\n (:durative-action a))",
             "bad.pddl:2:3: error: durative actions (requirement :durative-actions) are not supported");
}

TEST(PddlParser, ReadsDerivedPredicatesAndRefusesMisuse) {
  const std::string head = "(define (domain ax) (:requirements :adl :derived-predicates) (:types t)\n"
                           " (:predicates (p ?a - t) (q ?a - t) (r ?a - t))\n";
  const Domain d = parse_domain(head + " (:derived (q ?x) (or (p ?x) (exists (?y - t) (r ?y)))))", "ax.pddl");
  ASSERT_EQ(d.axioms.size(), 1U);
  EXPECT_TRUE(d.is_derived("q"));
  EXPECT_FALSE(d.is_derived("p"));
  EXPECT_EQ(d.axioms[0].params[0].type, "t");  // an untyped head takes the declaration's types
  EXPECT_EQ(d.axioms[0].body.kind, octamp::pddl::Condition::Kind::Or);
  bad_domain(head + " (:derived (s ?x) (p ?x)))", "unknown predicate 's' in (:derived ...)", 3);
  bad_domain(head + " (:derived (q ?x ?y) (p ?x)))", "predicate 'q' takes 1 argument(s), 2 given", 3);
  bad_domain(head + " (:derived (q ?x) (p ?z)))", "unknown variable '?z'", 3);
  bad_domain(head + " (:derived (q ?x) (p ?x))\n (:action a :parameters (?x - t) :effect (q ?x)))",
             "derived predicate 'q' cannot be an effect (of action 'a')", 4);
  const Domain undeclared = accepted_domain("(define (domain ax) (:requirements :strips) (:predicates (p) (q))\n (:derived (q) (p)))",
                                            ":derived-predicates", "(:derived ...) used", 2);
  EXPECT_TRUE(undeclared.is_derived("q"));
  const Domain ok = parse_domain(head + " (:derived (q ?x) (p ?x)))", "ax.pddl");
  expect_error([&] { (void)parse_problem("(define (problem a1) (:domain ax) (:objects o - t)\n (:init (q o)) (:goal (p o)))", "a1.pddl", ok); },
               "derived predicate 'q' in :init", 2);
}

// ---------------------------------------------------------------------------------------------
// Undeclared requirements: a supported construct used without its requirement is
// read as if declared, as Fast Downward reads it, with one warning naming file, line and the
// requirement to declare.

namespace {

/// One construct: the task uses it; `requirement` is declared in one copy of the domain and
/// left out of the other, which must plan the same and warn once in `file` at `line`.
struct UndeclaredUse {
  std::string name;
  std::string base;         ///< requirements both copies declare
  std::string requirement;  ///< the one only the declared copy has
  std::string body;         ///< the domain after its (:requirements ...) line, from line 2
  std::string problem;
  std::string file;  ///< where the warning must be: "d.pddl" or "p.pddl"
  int line;
  std::string cause;
  friend void PrintTo(const UndeclaredUse& u, std::ostream* os) { *os << u.name; }
};

const std::vector<UndeclaredUse> kUndeclaredUses = {
    {"types", ":strips", ":typing",
     " (:types box)\n"
     " (:predicates (at ?b - box) (done ?b - box))\n"
     " (:action finish :parameters (?b - box) :precondition (at ?b) :effect (done ?b)))",
     // the typed objects are not a second warning: the domain's names the one fix
     "(define (problem pr) (:domain d) (:objects b1 b2 - box) (:init (at b1) (at b2)) (:goal (and (done b1) (done b2))))",
     "d.pddl", 2, "(:types ...) used"},
    {"negative-precondition", ":strips", ":negative-preconditions",
     " (:predicates (lit ?x) (done ?x))\n"
     " (:action light :parameters (?x) :precondition (not (lit ?x)) :effect (and (lit ?x) (done ?x))))",
     "(define (problem pr) (:domain d) (:objects o) (:init) (:goal (done o)))", "d.pddl", 3,
     "a negative condition used in the precondition of 'light'"},
    {"equality", ":strips", ":equality",
     " (:predicates (at ?x))\n"
     " (:action go :parameters (?x ?y) :precondition (and (at ?x) (not (= ?x ?y))) :effect (and (at ?y) (not (at ?x)))))",
     "(define (problem pr) (:domain d) (:objects a b) (:init (at a)) (:goal (at b)))", "d.pddl", 3,
     "'=' used in the precondition of 'go'"},
    {"or", ":strips", ":disjunctive-preconditions",
     " (:predicates (red ?x) (blue ?x) (done ?x))\n"
     " (:action mark :parameters (?x) :precondition (or (red ?x) (blue ?x)) :effect (done ?x)))",
     "(define (problem pr) (:domain d) (:objects a b) (:init (blue b)) (:goal (done b)))", "d.pddl", 3,
     "'or' used in the precondition of 'mark'"},
    {"imply", ":strips", ":disjunctive-preconditions",
     " (:predicates (wet ?x) (dry ?x) (done ?x))\n"
     " (:action check :parameters (?x) :precondition (imply (wet ?x) (dry ?x)) :effect (done ?x)))",
     "(define (problem pr) (:domain d) (:objects a) (:init (wet a) (dry a)) (:goal (done a)))", "d.pddl", 3,
     "'imply' used in the precondition of 'check'"},
    {"exists", ":strips", ":existential-preconditions",
     " (:predicates (key ?k) (open))\n"
     " (:action unlock :parameters () :precondition (exists (?k) (key ?k)) :effect (open)))",
     "(define (problem pr) (:domain d) (:objects k1) (:init (key k1)) (:goal (open)))", "d.pddl", 3,
     "'exists' used in the precondition of 'unlock'"},
    {"forall-precondition", ":strips", ":universal-preconditions",
     " (:predicates (ready ?x) (launched))\n"
     " (:action launch :parameters () :precondition (forall (?x) (ready ?x)) :effect (launched))\n"
     " (:action prepare :parameters (?x) :effect (ready ?x)))",
     "(define (problem pr) (:domain d) (:objects a b) (:init) (:goal (launched)))", "d.pddl", 3,
     "'forall' used in the precondition of 'launch'"},
    {"when", ":strips", ":conditional-effects",
     " (:predicates (powered) (light))\n"
     " (:action switch :parameters () :effect (when (powered) (light)))\n"
     " (:action power :parameters () :effect (powered)))",
     "(define (problem pr) (:domain d) (:init) (:goal (light)))", "d.pddl", 3, "'when' used in the effect of 'switch'"},
    {"forall-effect", ":strips", ":conditional-effects",
     " (:predicates (clean ?x))\n"
     " (:action wash-all :parameters () :effect (forall (?x) (clean ?x))))",
     "(define (problem pr) (:domain d) (:objects a b) (:init) (:goal (and (clean a) (clean b))))", "d.pddl", 3,
     "'forall' used in the effect of 'wash-all'"},
    {"functions", ":strips", ":action-costs",
     " (:predicates (at ?x) (road ?x ?y))\n"
     " (:functions (total-cost) (len ?x ?y))\n"
     " (:action drive :parameters (?x ?y) :precondition (and (at ?x) (road ?x ?y))\n"
     "   :effect (and (at ?y) (not (at ?x)) (increase (total-cost) (len ?x ?y)))))",
     // the cheapest plan (cost 2) is longer than the shortest (cost 5): costs are read
     "(define (problem pr) (:domain d) (:objects a b c)\n"
     " (:init (at a) (road a b) (road b c) (road a c) (= (len a b) 1) (= (len b c) 1) (= (len a c) 5) (= (total-cost) 0))\n"
     " (:goal (at c)) (:metric minimize (total-cost)))",
     "d.pddl", 3, "(:functions ...) used"},
    {"increase", ":strips", ":action-costs",
     " (:predicates (at ?x) (road ?x ?y))\n"
     " (:action drive :parameters (?x ?y) :precondition (and (at ?x) (road ?x ?y))\n"
     "   :effect (and (at ?y) (not (at ?x)) (increase (total-cost) 1))))",
     "(define (problem pr) (:domain d) (:objects a b) (:init (at a) (road a b)) (:goal (at b)))", "d.pddl", 4,
     "'increase' used in the effect of 'drive'"},
    {"derived", ":strips", ":derived-predicates",
     " (:predicates (edge ?x ?y) (reach ?x ?y) (done))\n"
     " (:derived (reach ?x ?y) (edge ?x ?y))\n"
     " (:action finish :parameters (?x ?y) :precondition (reach ?x ?y) :effect (done)))",
     "(define (problem pr) (:domain d) (:objects a b) (:init (edge a b)) (:goal (done)))", "d.pddl", 3,
     "(:derived ...) used"},
    // the goal is the problem's: the warning names the problem file (petri-net-alignment of the IPC)
    {"negative-goal", ":strips", ":negative-preconditions",
     " (:predicates (p ?x) (q ?x))\n"
     " (:action a :parameters (?x) :precondition (p ?x) :effect (and (q ?x) (not (p ?x)))))",
     "(define (problem pr) (:domain d) (:objects o)\n (:init (p o))\n (:goal (and (q o) (not (p o)))))", "p.pddl", 3,
     "a negative condition used in :goal"},
};

class UndeclaredRequirement : public ::testing::TestWithParam<UndeclaredUse> {};

}  // namespace

TEST_P(UndeclaredRequirement, IsReadAsDeclaredWithOneWarningNamingLineAndRequirement) {
  const UndeclaredUse& u = GetParam();
  const std::string head = "(define (domain d) (:requirements ";
  const Domain declared = parse_domain(head + u.base + " " + u.requirement + ")\n" + u.body, "d.pddl");
  const auto declared_problem = parse_problem(u.problem, "p.pddl", declared);
  ASSERT_TRUE(declared.warnings.empty()) << declared.warnings.front().str();
  ASSERT_TRUE(declared_problem.warnings.empty()) << declared_problem.warnings.front().str();

  const Domain undeclared = parse_domain(head + u.base + ")\n" + u.body, "d.pddl");
  const auto undeclared_problem = parse_problem(u.problem, "p.pddl", undeclared);
  auto warnings = undeclared.warnings;
  warnings.insert(warnings.end(), undeclared_problem.warnings.begin(), undeclared_problem.warnings.end());
  expect_one_warning(warnings, u.file, u.requirement, u.cause, u.line);

  const auto as_declared = octamp::planning::plan_problem(declared, declared_problem, {});
  const auto as_written = octamp::planning::plan_problem(undeclared, undeclared_problem, {});
  ASSERT_EQ(as_declared.status, octamp::planning::SearchStatus::Solved);
  ASSERT_EQ(as_written.status, octamp::planning::SearchStatus::Solved);
  EXPECT_FALSE(as_written.plan.empty());
  EXPECT_EQ(as_written.plan, as_declared.plan);
  EXPECT_EQ(as_written.cost, as_declared.cost);
  // the outcome carries the warning to the caller (octamp plan prints it)
  ASSERT_EQ(as_written.warnings.size(), 1U);
  EXPECT_EQ(as_written.warnings.front().str(), warnings.front().str());
  EXPECT_TRUE(as_declared.warnings.empty());
  // the independent validator reads the undeclared task the same way
  const auto v = octamp::planning::validate_plan(undeclared, undeclared_problem, as_written.plan);
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_EQ(v.cost, as_written.cost);
}

INSTANTIATE_TEST_SUITE_P(EachConstruct, UndeclaredRequirement, ::testing::ValuesIn(kUndeclaredUses),
                         [](const auto& row) {
                           std::string n = row.param.name;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(PddlParser, AProblemMayDeclareWhatItsGoalUses) {
  const std::string domain =
      "(define (domain d) (:requirements :strips) (:predicates (p ?x) (q ?x))\n"
      " (:action a :parameters (?x) :precondition (p ?x) :effect (and (q ?x) (not (p ?x)))))";
  const Domain d = parse_domain(domain, "d.pddl");
  EXPECT_TRUE(d.warnings.empty());
  // Fast Downward joins the domain's and the problem's requirements; so does octamp
  const auto p = parse_problem("(define (problem pr) (:domain d) (:requirements :negative-preconditions) (:objects o)\n"
                               " (:init (p o)) (:goal (and (q o) (not (p o)))))",
                               "p.pddl", d);
  EXPECT_TRUE(p.warnings.empty()) << p.warnings.front().str();
  // a requirement the domain was warned about is not reported again for its problem
  const Domain warned = parse_domain(
      "(define (domain d) (:requirements :strips) (:predicates (p ?x) (q ?x))\n"
      " (:action a :parameters (?x) :precondition (not (q ?x)) :effect (and (q ?x) (not (p ?x)))))",
      "d.pddl");
  ASSERT_EQ(warned.warnings.size(), 1U);
  const auto again = parse_problem("(define (problem pr) (:domain d) (:objects o) (:init (p o)) (:goal (not (p o))))", "p.pddl",
                                   warned);
  EXPECT_TRUE(again.warnings.empty()) << again.warnings.front().str();
}

TEST(PddlParser, UnsupportedRequirementsStayErrorsWithFileAndLine) {
  // declared: refused at the declaration
  bad_domain("(define (domain n)\n (:requirements :strips\n :fluents))",
             "bad.pddl:3:2: error: unsupported requirement ':fluents': numeric fluents other than action costs", 3, 2);
  bad_domain("(define (domain n) (:requirements :strips :timed-initial-literals))", "temporal planning is not supported", 1);
  bad_domain("(define (domain n) (:requirements :strips :preferences))",
             "preferences and state-trajectory constraints are not supported", 1);
  // undeclared: refused where used, naming the requirement (no warning comes first: nothing is read)
  bad_domain("(define (domain n) (:requirements :strips :action-costs) (:predicates (p))\n (:functions (fuel) (total-cost))\n"
             " (:action a :parameters () :effect (and (p) (decrease (fuel) 1))))",
             "numeric effect 'decrease' in the effect of 'a' is not supported (requirement :numeric-fluents", 3);
  expect_error([] {
    const Domain d = parse_domain("(define (domain n) (:requirements :strips) (:predicates (p)))", "d.pddl");
    (void)parse_problem("(define (problem pr) (:domain n)\n (:init (at 5 (p))) (:goal (p)))", "p.pddl", d);
  }, "p.pddl:2:10: error: timed initial literals (requirement :timed-initial-literals) are not supported", 2);
}

TEST(PddlParser, AnErrorCarriesTheWarningsGivenBeforeIt) {
  // 'forall' undeclared (a warning at line 3), then an undeclared predicate (the error, line 4)
  const std::string text =
      "(define (domain d) (:requirements :strips)\n (:predicates (ready ?x) (launched))\n"
      " (:action launch :parameters () :precondition (forall (?x) (ready ?x)) :effect (launched))\n"
      " (:action prepare :parameters (?x) :effect (steady ?x)))\n";
  try {
    (void)parse_domain(text, "warned.pddl");
    FAIL() << "an undeclared predicate was accepted";
  } catch (const octamp::pddl::PddlError& e) {
    EXPECT_EQ(e.where().line, 4) << e.what();
    ASSERT_EQ(e.earlier_warnings().size(), 1U) << e.what();
    EXPECT_EQ(e.earlier_warnings()[0].rfind("warned.pddl:3:", 0), 0U) << e.earlier_warnings()[0];
    EXPECT_NE(e.earlier_warnings()[0].find(":universal-preconditions"), std::string::npos) << e.earlier_warnings()[0];
  }
  // a problem's error carries the problem's own warnings; with none given, none
  const Domain d = mini();
  try {
    (void)parse_problem("(define (problem q) (:domain mini) (:objects) (:init) (:goal (nonsense)))", "q.pddl", d);
    FAIL() << "an unknown goal predicate was accepted";
  } catch (const octamp::pddl::PddlError& e) {
    EXPECT_TRUE(e.earlier_warnings().empty());
  }
}

TEST(PddlParser, NegationIsPddlOnePointTwosNameForNegativePreconditions) {
  const Domain d = parse_domain(
      "(define (domain n) (:requirements :strips :negation) (:predicates (p ?x) (q ?x))\n"
      " (:action a :parameters (?x) :precondition (not (p ?x)) :effect (p ?x)))",
      "negation.pddl");
  EXPECT_TRUE(d.warnings.empty()) << d.warnings.front().str();
  EXPECT_TRUE(d.find_action("a")->precondition.as_literals());
}
