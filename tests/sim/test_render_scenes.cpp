// The project's scenes (models/scenes) render headless from their front, side and top cameras,
// what each camera shows is where the objects are, and snapshots leave a scripted run unchanged.

#include <gtest/gtest.h>

#include "render_test_util.hpp"
#include "sim/control/scripted.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/snapshot_recorder.hpp"

namespace octamp::sim {
namespace {

using namespace octamp::sim::testing;

class RenderScenesTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    model = load_model_file(std::string(OCTAMP_SOURCE_DIR) + "/models/scenes/" + GetParam() + ".xml");
    ASSERT_NE(model, nullptr);
    data = make_forward_data(*model);
    for (int i = 0; i < 50; ++i) mj_step(model.get(), data.get());  // let objects settle
    renderer = std::make_unique<OffscreenRenderer>(*model);
  }

  // Body whose geom is seen where the point projects in `camera`, or -1.
  int body_seen(const GeomIdImage& ids, const char* camera, std::array<double, 3> point) const {
    const int cam = mj_name2id(model.get(), mjOBJ_CAMERA, camera);
    const Pixel p = project(*model, *data, cam, point, ids.width, ids.height);
    EXPECT_TRUE(p.in_front);
    if (p.x < 0 || p.y < 0 || p.x >= ids.width || p.y >= ids.height) return -1;
    const int geom = ids.at(static_cast<int>(p.x), static_cast<int>(p.y));
    return geom < 0 ? -1 : model->geom_bodyid[geom];
  }

  std::array<double, 3> centre_of_mass(const char* body) const {
    const int id = mj_name2id(model.get(), mjOBJ_BODY, body);
    EXPECT_GE(id, 0) << body;
    return {data->xipos[3 * id], data->xipos[3 * id + 1], data->xipos[3 * id + 2]};
  }

  std::vector<std::string> objects() const {
    return GetParam() == "stacking" ? std::vector<std::string>{"whiteB", "blueB", "greenB"}
                                    : std::vector<std::string>{"bottle", "redC", "whiteC"};
  }

  ModelPtr model;
  DataPtr data;
  std::unique_ptr<OffscreenRenderer> renderer;
};

TEST_P(RenderScenesTest, EveryCameraShowsEveryObjectWhereItIs) {
  for (const char* camera : {"front", "side", "top"}) {
    const GeomIdImage ids = renderer->render_geom_ids(*data, NamedCamera{camera}, 640, 480);
    for (const std::string& object : objects()) {
      // by design the red cup stands upside down on the bottle and hides it from above
      if (object == "bottle" && std::string(camera) == "top") continue;
      auto point = centre_of_mass(object.c_str());
      if (object == "redC") {
        // covering the bottle, the cup's walls reach down over the bottle's neck (its centre of
        // mass lies inside the bottle's outline); its floor stands on the mouth, above it
        const int id = mj_name2id(model.get(), mjOBJ_BODY, "redC");
        point = {data->xpos[3 * id], data->xpos[3 * id + 1], data->xpos[3 * id + 2] - 0.003};
      }
      EXPECT_EQ(body_seen(ids, camera, point), mj_name2id(model.get(), mjOBJ_BODY, object.c_str()))
          << object << " from " << camera;
    }
  }
}

TEST_P(RenderScenesTest, TopViewShowsTheThreeTableParts) {
  const GeomIdImage ids = renderer->render_geom_ids(*data, NamedCamera{"top"}, 640, 480);
  for (const char* part : {"tablel", "tablem", "tabler"}) {
    auto p = centre_of_mass(part);
    // between the object standing in the middle of the part and the camera, which looks down
    // from beyond the table's far edge (a point behind a tall container would be hidden)
    p[0] += 0.11;
    p[2] += 0.02;  // the top surface
    EXPECT_EQ(body_seen(ids, "top", p), mj_name2id(model.get(), mjOBJ_BODY, part)) << part;
  }
}

TEST_P(RenderScenesTest, ColourFramesAreLitAndShowTheObjects) {
  for (const char* camera : {"front", "side", "top"}) {
    // the scenes' headlight is dim and matt, so even the view straight down is not blown out
    const Image image = renderer->render(*data, NamedCamera{camera});
    // neither black nor blown out: the table region has mid-range brightness
    const int cam = mj_name2id(model.get(), mjOBJ_CAMERA, camera);
    // a point of tablem's top 10 cm beside its centre: free of the objects and their shadows
    auto probe = centre_of_mass("tablem");
    probe[0] += 0.1;
    probe[2] += 0.02;
    const Pixel p = project(*model, *data, cam, probe, 640, 480);
    const Rgb table = image.at(static_cast<int>(p.x), static_cast<int>(p.y));
    const int brightness = table.r + table.g + table.b;
    EXPECT_GT(brightness, 150) << camera;
    EXPECT_LT(brightness, 3 * 254) << camera << " table is saturated white";
  }
  if (GetParam() == "stacking") {
    const Image front = renderer->render(*data, NamedCamera{"front"});
    const int cam = mj_name2id(model.get(), mjOBJ_CAMERA, "front");
    const Pixel blue = project(*model, *data, cam, centre_of_mass("blueB"), 640, 480);
    const Pixel green = project(*model, *data, cam, centre_of_mass("greenB"), 640, 480);
    EXPECT_EQ(hue_of(front.at(static_cast<int>(blue.x), static_cast<int>(blue.y))), Hue::blue);
    const Rgb g = front.at(static_cast<int>(green.x), static_cast<int>(green.y));
    EXPECT_GT(g.g, g.r + 30) << "greenB must look green";
    EXPECT_GT(g.g, g.b + 30) << "greenB must look green";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, RenderScenesTest, ::testing::Values("stacking", "pouring"));


// The same scripted pick in the stacking scene, once with a SnapshotRecorder observing every step
// (frame sequence) and the action (snapshot), once without: the end states must match bit for bit.
TEST(RenderScenesDeterminism, ScriptedPickIsBitIdenticalWithSnapshotsOn) {
  const Model model = Model::scene("stacking");
  const auto run = [&](SnapshotRecorder* recorder) {
    World world(model);
    Robot robot(model);
    // from the rest posture, as every run starts (the scene's zero posture is the straight-up
    // singular arm, from which damped least squares may take a poor branch)
    setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
    if (recorder != nullptr) robot.setObserver([&](const World& w) { recorder->after_step(*w.raw()); });
    robot.wait(world, 0.2);
    const ScriptResult result = pickFromTop(world, robot, "whiteB");
    EXPECT_TRUE(result.ok) << result.failure;
    if (recorder != nullptr) recorder->after_action(*world.raw(), "pick-top whiteB tablel");
    return world.saveState();
  };
  OffscreenRenderer renderer(*model.raw());
  SnapshotRecorder recorder(renderer);
  FrameSequenceOptions sequence;
  sequence.directory = temp_dir("determinism");
  sequence.frames_per_second = 2.0;
  sequence.settings.width = 160;
  sequence.settings.height = 120;
  recorder.record_sequence(sequence);

  const WorldState with_snapshots = run(&recorder);
  const WorldState without = run(nullptr);
  EXPECT_GT(recorder.sequence()->frames_written(), 5);
  ASSERT_EQ(recorder.snapshots().size(), 1U);
  EXPECT_EQ(with_snapshots.time, without.time);
  EXPECT_EQ(with_snapshots.qpos, without.qpos);  // vector<double> ==: exact, element by element
  EXPECT_EQ(with_snapshots.qvel, without.qvel);
  EXPECT_EQ(with_snapshots.act, without.act);
  EXPECT_EQ(with_snapshots.ctrl, without.ctrl);
  EXPECT_EQ(with_snapshots.qacc_warmstart, without.qacc_warmstart);
}

}  // namespace
}  // namespace octamp::sim
