// Building schemata from an action context and a demonstration, traversal to the active leaf,
// emphasis, and preemption when the target is lost or out of reach.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/demonstration/segmenter.hpp"
#include "core/schema/knowledge_base.hpp"
#include "core/schema/schema_builder.hpp"
#include "core/schema/schema_traversal.hpp"
#include "core/schema/symbolic_action.hpp"

namespace octamp::schema {
namespace {

using demonstration::DemonstrationRecord;
using demonstration::DemonstrationSample;
using motion::GripperCommand;

// A pick of the bottle: approach, close inside the sphere, lift out (4 segments).
DemonstrationRecord pick_demo(const Pose& bottle) {
  DemonstrationRecord r;
  r.target_object = "bottle";
  double t = 0.0;
  const auto add = [&](const Eigen::Vector3d& offset, GripperCommand g = GripperCommand::None) {
    DemonstrationSample s;
    s.time = t;
    t += 0.002;
    s.target = bottle;
    s.end_effector = Pose::from(bottle.position + offset, Eigen::Quaterniond::Identity());
    s.gripper = g;
    r.samples.push_back(s);
  };
  for (int i = 0; i <= 400; ++i) add({0.5 - 0.45 * i / 400.0, 0.0, 0.0});
  add({0.05, 0.0, 0.0}, GripperCommand::Close);
  for (int i = 1; i <= 400; ++i) add({0.05, 0.0, 0.4 * i / 400.0});
  return r;
}

Schema grounded_pick() {
  const std::vector<SymbolicAction> plan{SymbolicAction::parse("place-top cup table"),
                                         SymbolicAction::parse("pick-side bottle table"),
                                         SymbolicAction::parse("pour water bottle cup")};
  const ActionContextKey key = context_at(plan, 1);
  const Schema abstract = make_abstract_schema(schema_label(key), "bottle", {"holding(hand, bottle)"});
  const Pose bottle = Pose::from({0.6, 0.1, 0.8}, Eigen::Quaterniond::Identity());
  return ground_schema(abstract, demonstration::Segmenter().segment(pick_demo(bottle)));
}

TEST(SchemaBuilder, AbstractSchemaHasTrueRootAndPlannerPostCondition) {
  const Schema s = make_abstract_schema("m1", "bottle", {"holding(hand,bottle)"});
  EXPECT_TRUE(s.root.releasers.empty());
  EXPECT_EQ(s.root.post_conditions, (std::vector<Condition>{"holding(hand, bottle)"}));
  EXPECT_TRUE(s.root.children.empty());
  EXPECT_FALSE(s.is_grounded());
  EXPECT_EQ(traverse(s, {}).status, TraversalStatus::Blocked);
  EXPECT_THROW((void)make_abstract_schema("bad label", "bottle", {}), std::invalid_argument);
}

TEST(SchemaBuilder, SegmentsBecomeChainedLeaves) {
  const Schema s = grounded_pick();
  ASSERT_TRUE(s.is_grounded());
  const auto leaves = s.leaves();
  ASSERT_EQ(leaves.size(), 4u);
  const std::string m = s.label();
  EXPECT_EQ(m, "place-top_cup_table__pick-side_bottle_table__pour_water_bottle_cup");
  for (std::size_t j = 0; j < leaves.size(); ++j) {
    EXPECT_EQ(leaves[j]->label, m + "_s" + std::to_string(j + 1));
    EXPECT_EQ(leaves[j]->object, "bottle");
    EXPECT_EQ(leaves[j]->post_conditions.front(), leaves[j]->head() + ".done");
    if (j == 0)
      EXPECT_TRUE(leaves[j]->releasers.empty());
    else
      EXPECT_EQ(leaves[j]->releasers, (std::vector<Condition>{leaves[j - 1]->head() + ".done"}));
  }
  // sJ sets the schema's post-condition; s2 ends with the grasp
  EXPECT_EQ(leaves.back()->post_conditions.back(), "holding(hand, bottle)");
  EXPECT_EQ(leaves[1]->gripper_at_end, GripperCommand::Close);
  EXPECT_EQ(leaves[0]->gripper_at_end, GripperCommand::None);
  // straight approach and lift: point-to-point primitives ending where the demonstration did
  EXPECT_EQ(leaves[0]->primitive->kind(), motion::PrimitiveKind::Linear);
  EXPECT_LT((leaves[1]->primitive->goal().position - Eigen::Vector3d(0.05, 0, 0)).norm(), 1e-9);
  // and the tree prints in the paper's notation
  EXPECT_EQ(parse_schema(print_schema(s)).leaves().size(), 4u);
}

TEST(SchemaBuilder, LearnFromDemonstrationChecksTheTarget) {
  const Schema abstract = make_abstract_schema("m1", "bottle", {"holding(hand, bottle)"});
  DemonstrationRecord record = pick_demo(Pose::identity());
  EXPECT_EQ(learn_from_demonstration(abstract, record).leaves().size(), 4u);
  record.target_object = "cup";
  EXPECT_THROW((void)learn_from_demonstration(abstract, record), std::invalid_argument);
  EXPECT_THROW((void)ground_schema(grounded_pick(), {}), std::invalid_argument);
}

TEST(SchemaTraversal, WalksTheSegmentsInOrder) {
  const Schema s = grounded_pick();
  const auto leaves = s.leaves();
  ConditionSet truths;
  for (const Behaviour* expected : leaves) {
    const TraversalResult r = traverse(s, truths);
    ASSERT_EQ(r.status, TraversalStatus::Active);
    EXPECT_EQ(r.leaf, expected);
    for (const auto& c : r.leaf->post_conditions) truths.insert(c);
  }
  EXPECT_EQ(traverse(s, truths).status, TraversalStatus::Done);
}

TEST(SchemaTraversal, EmphasisResolvesConflictsBetweenReleasedChildren) {
  Schema s = parse_schema(
      "schema(m(o), [(a(o), TRUE), (b(p), TRUE)], goal)\n"
      "schema(a(o), [], a(o).done)\n"
      "schema(b(p), [], b(p).done)\n");
  EXPECT_EQ(traverse(s, {}).leaf->label, "a");  // tie: demonstrated order
  s.root.children[1].emphasis = 0.9;
  s.root.children[0].emphasis = 0.2;
  EXPECT_EQ(traverse(s, {}).leaf->label, "b");
  // the most emphasised child is skipped once done
  EXPECT_EQ(traverse(s, {"b(p).done"}).leaf->label, "a");
  EXPECT_EQ(traverse(s, {"b(p).done", "a(o).done"}).status, TraversalStatus::Blocked);
  EXPECT_EQ(traverse(s, {"goal"}).status, TraversalStatus::Done);
}

TEST(SchemaTraversal, FallsBackWhenTheBestSubtreeIsBlocked) {
  Schema s = parse_schema(
      "schema(m, [(g, TRUE), (h, TRUE)], goal)\n"
      "schema(g, [(g1, never)], TRUE)\n"
      "schema(g1, [], g1.done)\n"
      "schema(h, [], h.done)\n");
  s.root.children[0].emphasis = 1.0;
  const auto r = traverse(s, {});
  ASSERT_EQ(r.status, TraversalStatus::Active);
  EXPECT_EQ(r.leaf->label, "h");
}

TEST(Emphasis, InverseDistanceSquashedToUnitInterval) {
  EXPECT_DOUBLE_EQ(emphasis_from_distance(0.0, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(emphasis_from_distance(0.2, 0.2), 0.5);
  EXPECT_LT(emphasis_from_distance(100.0, 0.2), 0.01);
  EXPECT_GT(emphasis_from_distance(0.1, 0.2), emphasis_from_distance(0.3, 0.2));
}

TEST(SchemaExecution, RunsToSuccessAndSetsThePostCondition) {
  SchemaExecution run(grounded_pick());
  const Pose bottle = Pose::from({0.6, 0.1, 0.8}, Eigen::Quaterniond::Identity());
  const ObjectObservation seen[] = {{"bottle", bottle}};
  Pose hand = Pose::from({1.0, 0.1, 0.8}, Eigen::Quaterniond::Identity());
  int steps = 0;
  double last_emphasis = 0.0;
  while (run.tick(hand, seen) == ExecutionStatus::Running) {
    ASSERT_NE(run.active_leaf(), nullptr);
    // emphasis follows the hand: it rises as the hand gets closer
    const double e = run.schema().root.emphasis;
    EXPECT_GE(e, last_emphasis - 1e-12);
    last_emphasis = e;
    hand.position = (hand.position + bottle.position) / 2.0;
    run.complete_active_leaf();
    ++steps;
  }
  EXPECT_EQ(steps, 4);
  EXPECT_EQ(run.status(), ExecutionStatus::Succeeded);
  EXPECT_TRUE(run.conditions().contains("holding(hand, bottle)"));
  EXPECT_THROW(run.complete_active_leaf(), std::logic_error);
}

// Every node of the running schema whose object is `object`, with its emphasis.
void collect_emphasis(const Behaviour& b, const std::string& object, std::vector<double>& out) {
  if (b.object == object) out.push_back(b.emphasis);
  for (const auto& c : b.children) collect_emphasis(c, object, out);
}

TEST(SchemaExecution, EmphasisFollowsTheHandTickByTick) {
  constexpr double kScale = 0.2;  // ExecutionConfig's default emphasis scale
  SchemaExecution run(grounded_pick());
  const Pose bottle = Pose::from({0.6, 0.1, 0.8}, Eigen::Quaterniond::Identity());
  // the cup is another object: its distance must not change the bottle schema's emphasis
  const Eigen::Vector3d towards(-1.0, 0.0, 0.0);
  const Eigen::Vector3d hand_far = bottle.position - 0.5 * towards;  // 0.5 m away, on the -x side
  std::size_t node_count = 0;
  std::vector<double> last;
  const auto tick_at = [&](const Eigen::Vector3d& hand_position, const Eigen::Vector3d& cup_position) {
    const ObjectObservation seen[] = {{"cup", Pose::from(cup_position, Eigen::Quaterniond::Identity())},
                                      {"bottle", bottle}};
    EXPECT_EQ(run.tick(Pose::from(hand_position, Eigen::Quaterniond::Identity()), seen), ExecutionStatus::Running);
    std::vector<double> now;
    collect_emphasis(run.schema().root, "bottle", now);
    const double expected = kScale / (kScale + (hand_position - bottle.position).norm());
    for (const double e : now) {
      EXPECT_GE(e, 0.0);
      EXPECT_LE(e, 1.0);
      EXPECT_NEAR(e, expected, 1e-12);
    }
    return now;
  };

  // 50 ticks toward the bottle, 1 cm per tick, ending in contact; the cup wanders meanwhile
  for (int i = 0; i <= 50; ++i) {
    const Eigen::Vector3d hand = hand_far + 0.01 * i * towards;
    const std::vector<double> now = tick_at(hand, Eigen::Vector3d(0.2 + 0.3 * std::sin(i), -0.4, 0.8));
    if (i == 0) {
      node_count = now.size();
      ASSERT_EQ(node_count, 1 + run.schema().leaves().size()) << "root and every leaf track the bottle";
      ASSERT_GE(node_count, 3u);
      for (const double e : now) EXPECT_NEAR(e, kScale / (kScale + 0.5), 1e-12);
    } else {
      ASSERT_EQ(now.size(), node_count);
      for (std::size_t k = 0; k < now.size(); ++k) EXPECT_GT(now[k], last[k]) << "tick " << i << " node " << k;
    }
    last = now;
  }
  for (const double e : last) EXPECT_NEAR(e, 1.0, 1e-9) << "contact";

  // and back out along another direction: strictly decreasing every tick
  const Eigen::Vector3d away = Eigen::Vector3d(0.0, 1.0, 1.0).normalized();
  for (int i = 1; i <= 50; ++i) {
    const std::vector<double> now = tick_at(bottle.position + 0.01 * i * away, Eigen::Vector3d(0.2, -0.4 + 0.01 * i, 0.8));
    ASSERT_EQ(now.size(), node_count);
    for (std::size_t k = 0; k < now.size(); ++k) EXPECT_LT(now[k], last[k]) << "tick " << i << " node " << k;
    last = now;
  }
  for (const double e : last) EXPECT_NEAR(e, kScale / (kScale + 0.5), 1e-12);
  // moving the hand never completed a leaf: the first segment is still the one to run
  ASSERT_NE(run.active_leaf(), nullptr);
  EXPECT_EQ(run.active_leaf()->label, run.schema().leaves().front()->label);
}

TEST(SchemaExecution, EmphasisFollowsAMovingObject) {
  // the hand holds still and the bottle comes closer, then leaves: emphasis is recomputed from
  // the current observation every tick, not remembered
  SchemaExecution run(grounded_pick());
  const Pose hand = Pose::from({0.3, 0.0, 0.8}, Eigen::Quaterniond::Identity());
  double last = -1.0;
  for (int i = 0; i <= 40; ++i) {
    const Pose bottle = Pose::from({0.3 + 0.4 - 0.01 * i, 0.0, 0.8}, Eigen::Quaterniond::Identity());
    const ObjectObservation seen[] = {{"bottle", bottle}};
    ASSERT_EQ(run.tick(hand, seen), ExecutionStatus::Running);
    const double e = run.schema().root.emphasis;
    EXPECT_NEAR(e, emphasis_from_distance(0.4 - 0.01 * i, 0.2), 1e-12);
    EXPECT_GT(e, last);
    last = e;
  }
  EXPECT_NEAR(last, 1.0, 1e-9);
  for (int i = 1; i <= 40; ++i) {
    const ObjectObservation seen[] = {{"bottle", Pose::from({0.3, 0.01 * i, 0.8}, Eigen::Quaterniond::Identity())}};
    ASSERT_EQ(run.tick(hand, seen), ExecutionStatus::Running);
    EXPECT_LT(run.schema().root.emphasis, last);
    EXPECT_GE(run.schema().root.emphasis, 0.0);
    last = run.schema().root.emphasis;
  }
  EXPECT_NEAR(last, 0.2 / (0.2 + 0.4), 1e-12);
}

TEST(SchemaExecution, PreemptsWhenTheTargetDisappears) {
  SchemaExecution run(grounded_pick());
  const Pose hand = Pose::identity();
  const ObjectObservation seen[] = {{"bottle", Pose::from({0.6, 0.1, 0.8}, Eigen::Quaterniond::Identity())}};
  ASSERT_EQ(run.tick(hand, seen), ExecutionStatus::Running);
  run.complete_active_leaf();
  const ObjectObservation others[] = {{"cup", Pose::identity()}};
  EXPECT_EQ(run.tick(hand, others), ExecutionStatus::Preempted);
  EXPECT_EQ(run.cause(), PreemptionCause::ObjectLost);
  EXPECT_EQ(run.active_leaf(), nullptr);
  EXPECT_FALSE(run.conditions().contains("holding(hand, bottle)"));
  // preemption is final: the object coming back does not resume a stale motion
  EXPECT_EQ(run.tick(hand, seen), ExecutionStatus::Preempted);
}

TEST(SchemaExecution, PreemptsWhenTheTargetIsOutOfReach) {
  ExecutionConfig config;
  config.reach_radius = 1.0;
  SchemaExecution run(grounded_pick(), config);
  const ObjectObservation far[] = {{"bottle", Pose::from({1.5, 0.0, 0.8}, Eigen::Quaterniond::Identity())}};
  EXPECT_EQ(run.tick(Pose::identity(), far), ExecutionStatus::Preempted);
  EXPECT_EQ(run.cause(), PreemptionCause::OutOfReach);
  EXPECT_FALSE(run.conditions().contains("holding(hand, bottle)"));
}

TEST(SchemaExecution, CopiesKeepTheirOwnActiveLeaf) {
  SchemaExecution run(grounded_pick());
  const ObjectObservation seen[] = {{"bottle", Pose::from({0.6, 0.1, 0.8}, Eigen::Quaterniond::Identity())}};
  ASSERT_EQ(run.tick(Pose::identity(), seen), ExecutionStatus::Running);
  const SchemaExecution copy = run;
  EXPECT_EQ(copy.active_leaf()->label, run.active_leaf()->label);
  EXPECT_NE(copy.active_leaf(), run.active_leaf());
}

}  // namespace
}  // namespace octamp::schema
