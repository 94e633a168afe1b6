// The PDDL parser accepts the project's domains and rejects broken input with a located,
// specific message.
#include <gtest/gtest.h>

#include <string>

#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"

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

}  // namespace

TEST(PddlParser, AcceptsTheProjectDomains) {
  for (const std::string task : {"stacking", "pouring"}) {
    const Domain d = octamp::pddl::load_domain(kDir + "/scenarios/" + task + "/domain.pddl");
    EXPECT_EQ(d.name, task);
    EXPECT_TRUE(d.find_action("pick-top"));
    EXPECT_TRUE(d.find_predicate("on"));
    const auto p = octamp::pddl::load_problem(kDir + "/scenarios/" + task + "/problems/table2.pddl", d);
    EXPECT_FALSE(p.goal.empty());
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
  EXPECT_EQ(d.find_action("a")->del.size(), 1U);
}

TEST(PddlParser, ParsesTypesConstantsAndLiterals) {
  const Domain d = mini();
  EXPECT_TRUE(d.is_subtype("box", "object"));
  EXPECT_FALSE(d.is_subtype("box", "place"));
  const auto* put = d.find_action("put");
  ASSERT_TRUE(put);
  ASSERT_EQ(put->precondition.size(), 3U);
  EXPECT_TRUE(put->precondition[1].negated);
  EXPECT_TRUE(put->precondition[2].atom.is_equality());
  EXPECT_EQ(put->add.size(), 1U);
  EXPECT_EQ(put->del.size(), 1U);
}

TEST(PddlParser, RejectsSyntaxErrorsWithLineAndColumn) {
  bad_domain("(define (domain x)\n  (:predicates (p ?x)\n", "found end of file", 3, 1);
  bad_domain("(define (domain x) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (p ?x) :effect (p ?x))",
             "unexpected end of file: missing ')' to close the domain definition opened at 1:1");
  bad_domain("(define (domian x))", "expected 'domain'", 1, 10);
  bad_domain("(define (domain x) (:predicates (p ?x)) # )", "unexpected character '#'", 1, 41);
  bad_domain("(define (domain x)\n (:predicates (p x)))", "expected a variable (?name)", 2, 18);
  bad_domain("(define (domain x) (:predicates (p ?x))\n (:action a :parameters (?x) :precondition (or (p ?x) (p ?x)) :effect (p ?x)))",
             "'or' is not supported", 2);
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
  bad_domain("(define (domain x) (:requirements :typing) (:types t t))", "duplicate type 't'");
  bad_domain("(define (domain x) (:requirements :typing) (:types a - b b - a))", "derives from itself");
  bad_domain("(define (domain x) (:requirements :strips :fluents))", "unsupported requirement ':fluents'");
  bad_domain("(define (domain x) (:requirements :strips) (:types t))", ":types given but the domain does not declare :typing");
  bad_domain("(define (domain x) (:requirements :strips) (:predicates (p ?a))\n (:action a :parameters (?x) :precondition (not (p ?x)) :effect (p ?x)))",
             "does not declare :negative-preconditions", 2);
  bad_domain("(define (domain x) (:requirements :strips) (:predicates (p ?a))\n (:action a :parameters (?x ?y) :precondition (= ?x ?y) :effect (p ?x)))",
             "does not declare :equality", 2);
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
  bad_problem("(define (problem p) (:domain mini) (:objects air - place) (:goal (free air)))", "duplicate object 'air'");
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
  bad_problem("(define (problem p) (:domain mini) (:objects air - place) (:goal (free air)))",
              "duplicate object 'air' (already a constant of domain 'mini')");
}
