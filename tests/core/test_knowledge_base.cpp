// The knowledge-base notation: exact round trip both ways and located errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/schema/knowledge_base.hpp"
#include "tests/scratch_path.hpp"

namespace octamp::schema {
namespace {

// The paper's Fig. 2 schema, in canonical notation.
const char* const kFig2 =
    "schema(pick2pour_bottle_table(bottle), [(s1(bottle), TRUE), (s2(bottle), s1(bottle).done)], bottle.picked)\n"
    "schema(s1(bottle), [], s1(bottle).done)\n"
    "schema(s2(bottle), [], s2(bottle).done & bottle.picked)\n";

std::string error_of(std::string_view text) {
  try {
    (void)parse_knowledge_base(text, "kb.txt");
  } catch (const KnowledgeBaseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(KnowledgeBase, ParsesThePapersSchema) {
  const Schema s = parse_schema(kFig2, "fig2.kb");
  EXPECT_EQ(s.label(), "pick2pour_bottle_table");
  EXPECT_EQ(s.root.object, "bottle");
  EXPECT_TRUE(s.root.releasers.empty());
  EXPECT_EQ(s.root.post_conditions, (std::vector<Condition>{"bottle.picked"}));
  ASSERT_EQ(s.root.children.size(), 2u);
  EXPECT_TRUE(s.root.children[0].releasers.empty());
  EXPECT_EQ(s.root.children[1].releasers, (std::vector<Condition>{"s1(bottle).done"}));
  EXPECT_EQ(s.root.children[1].post_conditions, (std::vector<Condition>{"s2(bottle).done", "bottle.picked"}));
}

TEST(KnowledgeBase, CanonicalTextRoundTripsByteForByte) {
  EXPECT_EQ(print_schema(parse_schema(kFig2)), kFig2);
  const std::string two = std::string(kFig2) + "\n" +
                          "schema(stack(box), [(stack_s1(box), TRUE)], on(box, box) & not(holding(hand, box)))\n"
                          "schema(stack_s1(box), [], stack_s1(box).done)\n";
  const auto all = parse_knowledge_base(two);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(print_knowledge_base(all), two);
}

TEST(KnowledgeBase, SchemaRoundTripsThroughText) {
  Schema s;
  s.root = Behaviour{"m3", "cup", {}, {"in(cup, water)"}, {}, 0.0, std::nullopt, motion::GripperCommand::None};
  Behaviour inner{"m3_group", "cup", {"near(hand, cup)"}, {"m3_group(cup).done"}, {}, 0.7, std::nullopt,
                  motion::GripperCommand::None};
  inner.children.push_back(Behaviour{"m3_s1", "cup", {}, {"m3_s1(cup).done"}, {}, 0.0, std::nullopt,
                                     motion::GripperCommand::None});
  s.root.children.push_back(inner);
  s.root.children.push_back(Behaviour{"m3_s2", "", {"m3_group(cup).done"}, {"m3_s2.done", "in(cup, water)"}, {}, 0.0,
                                      std::nullopt, motion::GripperCommand::None});
  const std::string text = print_schema(s);
  EXPECT_EQ(parse_schema(text), s);
  EXPECT_EQ(print_schema(parse_schema(text)), text);
}

TEST(KnowledgeBase, NonCanonicalSpellingIsNormalised) {
  const char* messy =
      "% a comment\n"
      "schema( m(o) ,[ ( m_s1(o) ,TRUE ) ],on(a,b)&x.y ).\n"
      "schema(m_s1(o),[],m_s1(o).done)  % trailing comment\n";
  EXPECT_EQ(print_schema(parse_schema(messy)),
            "schema(m(o), [(m_s1(o), TRUE)], on(a, b) & x.y)\n"
            "schema(m_s1(o), [], m_s1(o).done)\n");
}

TEST(KnowledgeBase, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(error_of("schema(a(o), [(b(o) TRUE)], TRUE)\nschema(b(o), [], TRUE)"),
            "kb.txt:1:21: error: expected ',' between a child node and its pre-conditions, found 'TRUE'");
  EXPECT_EQ(error_of("schema(a(o), [], TRUE)\n\n  schema(a(o), [], x)"),
            "kb.txt:3:10: error: duplicate clause for 'a(o)' (first at line 1)");
  EXPECT_EQ(error_of("schema(a(o), [(b(o), TRUE)], TRUE)"), "kb.txt:1:16: error: child 'b(o)' has no schema clause");
  EXPECT_EQ(error_of("schema(a(o), [], TRUE"), "kb.txt:1:22: error: expected ')' closing the clause, found the end of the text");
  EXPECT_EQ(error_of("schema(a(o, p), [], TRUE)"),
            "kb.txt:1:11: error: expected ')' after the node's object (a node has one object), found ','");
  EXPECT_EQ(error_of("schema(a(o), [], TRUE & x)"), "kb.txt:1:23: error: TRUE cannot be combined with other conditions");
  EXPECT_EQ(error_of("schema(a(o), [], x $ y)"), "kb.txt:1:20: error: unexpected character '$'");
  EXPECT_EQ(error_of("schema(a, [(b, TRUE)], TRUE)\nschema(b, [(a, TRUE)], TRUE)"),
            "kb.txt:1:8: error: 'a' is part of a cycle of child links");
}

TEST(KnowledgeBase, RejectsTwoParentsAndSelfLoops) {
  EXPECT_NE(error_of("schema(a, [(c, TRUE)], TRUE)\nschema(b, [(c, TRUE)], TRUE)\nschema(c, [], TRUE)").find("already a child of 'a'"),
            std::string::npos);
  EXPECT_NE(error_of("schema(a, [(a, TRUE)], TRUE)").find("lists itself"), std::string::npos);
}

TEST(KnowledgeBase, PrintRejectsWhatTheNotationCannotHold) {
  Schema s;
  s.root.label = "has space";
  EXPECT_THROW((void)print_schema(s), std::invalid_argument);
  s.root.label = "ok";
  s.root.post_conditions = {"on(a,b)"};
  EXPECT_THROW((void)print_schema(s), std::invalid_argument);
  s.root.post_conditions = {"on(a, b)"};
  EXPECT_NO_THROW((void)print_schema(s));
}

TEST(Conditions, FromPlannerAtoms) {
  const std::vector<std::string> args{"tablem", "whiteb"};
  EXPECT_EQ(condition_from_atom("on", args), "on(tablem, whiteb)");
  EXPECT_EQ(condition_from_atom("on", args, /*negated=*/true), "not(on(tablem, whiteb))");
  EXPECT_EQ(condition_from_atom("handempty", {}), "handempty");
  EXPECT_EQ(canonical_condition("s1(bottle) . done"), "s1(bottle).done");
  EXPECT_THROW((void)canonical_condition("a & b"), std::invalid_argument);
}

}  // namespace
}  // namespace octamp::schema

namespace octamp::schema {
namespace {

TEST(KnowledgeBaseFile, SaveAndLoadRoundTrip) {
  const std::string path = octamp::test::scratch_path("roundtrip.kb").string();
  const std::vector<Schema> schemata = parse_knowledge_base(kFig2);
  save_knowledge_base(path, schemata);
  const auto loaded = load_knowledge_base(path);
  ASSERT_EQ(loaded.size(), 1u);
  EXPECT_EQ(loaded.front(), schemata.front());
  std::remove(path.c_str());
}

TEST(KnowledgeBaseFile, ErrorsNameTheFile) {
  const std::string path = octamp::test::scratch_path("bad.kb").string();
  {
    std::ofstream out(path);
    out << "schema(a, [], TRUE)\nschema(b, [, TRUE)\n";
  }
  try {
    (void)load_knowledge_base(path);
    FAIL() << "expected an error";
  } catch (const KnowledgeBaseError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 12);
  }
  std::remove(path.c_str());
  EXPECT_THROW((void)load_knowledge_base(path), KnowledgeBaseError);
}

}  // namespace
}  // namespace octamp::schema
