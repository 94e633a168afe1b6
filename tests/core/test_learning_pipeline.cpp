// The learning loop of the paper's Fig. 1 on core alone: an unseen action context gets an
// abstract schema, a demonstration grounds it, the database stores it; a later plan with other
// box colours finds it and executes it around an object that has moved.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/schema/schema_builder.hpp"
#include "core/schema/schema_traversal.hpp"
#include "core/schemadb/schema_database.hpp"
#include "tests/scratch_path.hpp"

namespace octamp {
namespace {

using schema::SymbolicAction;

// Teacher picks `box` from the top: straight down into the sphere, close, lift straight up.
demonstration::DemonstrationRecord demonstrate_pick(const Pose& box) {
  demonstration::DemonstrationRecord r;
  r.target_object = "whiteb";
  r.source = "synthetic teacher";
  r.recorded_at = "2026-12-12T18:00:00Z";
  const Eigen::Quaterniond down(Eigen::AngleAxisd(3.14159265358979, Eigen::Vector3d::UnitX()));
  double t = 0.0;
  const auto add = [&](const Eigen::Vector3d& offset, motion::GripperCommand g = motion::GripperCommand::None) {
    demonstration::DemonstrationSample s;
    s.time = t;
    t += 0.002;
    s.target = box;
    s.end_effector = Pose::from(box.position + offset, down);
    s.gripper = g;
    r.samples.push_back(s);
  };
  for (int i = 0; i <= 500; ++i) add({0.3 * (1.0 - i / 500.0), 0.0, 0.05 + 0.4 * (1.0 - i / 500.0)});
  add({0.0, 0.0, 0.05}, motion::GripperCommand::Close);
  for (int i = 1; i <= 300; ++i) add({0.0, 0.0, 0.05 + 0.3 * i / 300.0});
  return r;
}

TEST(LearningPipeline, LearnStoreRetrieveAndExecuteAroundAMovedObject) {
  const auto db_path = octamp::test::scratch_path("pipeline.sqlite");
  const auto colours = schema::abstraction_from_map({{"whiteb", "box"}, {"blueb", "box"}, {"greenb", "box"}});
  schemadb::SchemaDatabase db(db_path.string());

  // first plan: no context known yet, so a demonstration is requested
  const std::vector<SymbolicAction> plan1{SymbolicAction::parse("pick-top whiteb tablem"),
                                          SymbolicAction::parse("place-top whiteb blueb")};
  const auto seen1 = schema::context_at(plan1, 0);
  const auto key1 = schema::abstract(seen1, colours);
  ASSERT_FALSE(db.find(key1).has_value());
  const schema::Schema abstract =
      schema::make_abstract_schema(schema::schema_label(key1), "whiteb", {"holding(hand, whiteb)"});
  const Pose box_then = Pose::from({0.5, 0.0, 0.75}, Eigen::Quaterniond::Identity());
  const auto record = demonstrate_pick(box_then);
  db.insert(key1, seen1, schema::learn_from_demonstration(abstract, record), schemadb::provenance_of(record));

  // second plan, other colours: the same abstract context, found without a demonstration
  const std::vector<SymbolicAction> plan2{SymbolicAction::parse("pick-top greenb tablem"),
                                          SymbolicAction::parse("place-top greenb whiteb")};
  const auto stored = db.find(schema::abstract(schema::context_at(plan2, 0), colours));
  ASSERT_TRUE(stored.has_value());
  EXPECT_EQ(stored->provenance->sample_count, static_cast<std::int64_t>(record.samples.size()));

  // execute around the box that is now elsewhere and turned
  const Pose box_now = Pose::from({0.3, 0.35, 0.75}, Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ())));
  const schema::ObjectObservation seen[] = {{"whiteb", box_now}};
  schema::SchemaExecution run(stored->schema);
  Pose hand = Pose::from({0.2, -0.3, 1.2}, Eigen::Quaterniond(Eigen::AngleAxisd(3.14159265358979, Eigen::Vector3d::UnitX())));
  std::vector<motion::GripperCommand> commands;
  while (run.tick(hand, seen) == schema::ExecutionStatus::Running) {
    const schema::Behaviour& leaf = *run.active_leaf();
    const auto traj = leaf.primitive->generate_in_world(hand, box_now, 0.002, 2.0);
    hand = traj.back().pose;
    // each segment ends where it ended in the demonstration, relative to the moved box
    EXPECT_LT((geometry::express_in(box_now, hand).position - leaf.primitive->goal().position).norm(), 0.01)
        << leaf.label;
    commands.push_back(leaf.gripper_at_end);
    run.complete_active_leaf();
  }
  EXPECT_EQ(run.status(), schema::ExecutionStatus::Succeeded);
  EXPECT_TRUE(run.conditions().contains("holding(hand, whiteb)"));
  ASSERT_EQ(commands.size(), 4u);
  EXPECT_EQ(commands[1], motion::GripperCommand::Close);
}

}  // namespace
}  // namespace octamp
