// Every scene compiles and holds what the experiments need; load errors name file and line.

#include <algorithm>

#include <filesystem>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "sim/world/error.hpp"
#include "sim/world/world.hpp"
#include "tests/process_runner.hpp"
#include "tests/scratch_path.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using SceneLoad = testing::MujocoWarningsFail;

TEST_F(SceneLoad, EverySceneCompilesWithCamerasLightsAndTableParts) {
  for (const char* scene : {"stacking", "pouring"}) {
    SCOPED_TRACE(scene);
    const Model model = Model::scene(scene);
    for (const char* camera : {"front", "side", "top"}) {
      EXPECT_GE(model.findId(mjOBJ_CAMERA, camera), 0) << camera;
    }
    EXPECT_GE(model.raw()->nlight, 1);
    for (const char* part : {"tablel", "tablem", "tabler"}) {
      EXPECT_GE(model.findId(mjOBJ_BODY, part), 0) << part;
    }
    World world(model);
    world.step(10);
  }
}

TEST_F(SceneLoad, MujocoOwnProgramsLoadAndRunTheScenesUnchanged) {
  // the scene files as they are, read by MuJoCo's own sample programs (Debian's
  // libmujoco-samples, the package of MuJoCo's viewer `mujoco-simulate`) without octamp's code:
  // compiled to a binary model, loaded back, and stepped
  for (const char* scene : {"stacking", "pouring"}) {
    const std::string xml = std::string(OCTAMP_SOURCE_DIR) + "/models/scenes/" + scene + ".xml";
    const std::string mjb = octamp::test::scratch_path(std::string(scene) + ".mjb").string();
    const auto compiled = octamp::test::run_command("mujoco-compile " + xml + " " + mjb);
    EXPECT_EQ(compiled.code, 0) << compiled.out;
    EXPECT_NE(compiled.out.find("Done"), std::string::npos) << compiled.out;
    const auto ran = octamp::test::run_command("mujoco-testspeed " + mjb + " 200 1");
    EXPECT_EQ(ran.code, 0) << ran.out;
    EXPECT_NE(ran.out.find("Steps per second"), std::string::npos) << ran.out;
    std::filesystem::remove(mjb);
  }
}

TEST_F(SceneLoad, ScenesHoldTheirObjects) {
  const Model stacking = Model::scene("stacking");
  const World boxes(stacking);
  EXPECT_EQ(boxes.objectNames(), (std::vector<std::string>{"whiteB", "blueB", "greenB"}));
  const Model pouring = Model::scene("pouring");
  const World containers(pouring);
  EXPECT_EQ(containers.objectNames(), (std::vector<std::string>{"bottle", "redC", "whiteC"}));
}

TEST_F(SceneLoad, TablePartsAreAdjacentAndALittleOverTwiceTheWidestObject) {
  const Model model = Model::scene("pouring");
  const World world(model);
  double widest = 0.0;
  for (const std::string& object : world.objectNames()) {
    const AlignedBox box = world.localBoundingBox(object);
    widest = std::max({widest, box.sizes().x(), box.sizes().y()});
  }
  EXPECT_NEAR(widest, 0.08, 1e-3);  // the bottle
  double previous_right = 0.0;
  bool first = true;
  for (const char* part : {"tabler", "tablem", "tablel"}) {  // increasing y
    const AlignedBox box = world.worldBoundingBox(model.bodyId(part));
    const double width = box.sizes().y();
    EXPECT_GT(width, 2.0 * widest) << part;
    EXPECT_LT(width, 2.5 * widest) << part;
    if (!first) {
      EXPECT_NEAR(box.min().y(), previous_right, 1e-9) << part << " is not adjacent";
    }
    previous_right = box.max().y();
    first = false;
  }
}

TEST_F(SceneLoad, ContainersAreHollowWithAnOpeningAtTheirTop) {
  const Model model = Model::scene("pouring");
  const World world(model);
  for (const char* container : {"bottle", "whiteC", "redC"}) {
    const AlignedBox box = world.localBoundingBox(container);
    // body frame at the centre of the bottom, +z out of the opening
    EXPECT_NEAR(box.min().z(), 0.0, 1e-9) << container;
    EXPECT_GT(box.max().z(), 0.08) << container;
  }
}

TEST_F(SceneLoad, RedCupStandsUpsideDownOnTheBottleCoveringItsMouth) {
  const Model model = Model::scene("pouring");
  World world(model);
  world.step(100);
  const Pose cup = world.bodyPose("redC");
  const Pose bottle = world.bodyPose("bottle");
  EXPECT_LT((cup.orientation * Eigen::Vector3d::UnitZ()).z(), -0.999);
  EXPECT_NEAR(cup.position.head<2>().norm(), bottle.position.head<2>().norm(), 1e-3);
  EXPECT_TRUE(world.inContact(model.bodyId("redC"), model.bodyId("bottle")));
}

TEST_F(SceneLoad, AModelCollidingOnlySomeGeomsFindsTheirContactsAsTheWholeModelDoes) {
  // the pouring scene at rest: the water beads touch one another, the bottle's walls and
  // floor; the bottle and the cups stand on the table
  const Model model = Model::scene("pouring");
  World world(model);
  world.step(50);
  const mjModel* m = model.raw();
  std::vector<bool> keep(static_cast<std::size_t>(m->ngeom), true);
  int dropped = 0;
  for (int g = 0; g < m->ngeom; ++g)
    if (model.bodyName(m->geom_bodyid[g]).rfind("water", 0) == 0) keep[static_cast<std::size_t>(g)] = false, ++dropped;
  ASSERT_EQ(dropped, 30);
  const std::shared_ptr<const mjModel> checked = model.collidingOnly(keep);
  EXPECT_EQ(model.collidingOnly(keep), checked) << "made once per selection";

  MjDataPtr whole(mj_copyData(nullptr, m, world.raw())), some(mj_copyData(nullptr, m, world.raw()));
  mj_kinematics(m, whole.get());
  mj_collision(m, whole.get());
  mj_kinematics(checked.get(), some.get());
  mj_collision(checked.get(), some.get());
  std::vector<std::tuple<int, int, double>> expected, found;
  int with_water = 0;
  for (int c = 0; c < whole->ncon; ++c) {
    const mjContact& k = whole->contact[c];
    if (keep[static_cast<std::size_t>(k.geom1)] && keep[static_cast<std::size_t>(k.geom2)]) expected.emplace_back(k.geom1, k.geom2, k.dist);
    else ++with_water;
  }
  for (int c = 0; c < some->ncon; ++c) found.emplace_back(some->contact[c].geom1, some->contact[c].geom2, some->contact[c].dist);
  EXPECT_GT(with_water, 50) << "the beads are most of the scene's contacts";
  EXPECT_GE(expected.size(), 4U) << "the containers stand on the table";
  EXPECT_EQ(found, expected) << "the same contacts, to the bit, in the same order";
  EXPECT_THROW((void)model.collidingOnly(std::vector<bool>(3, true)), SimError);
}

TEST_F(SceneLoad, MissingFileErrorNamesThePath) {
  try {
    (void)Model::fromFile("/nonexistent/scene.xml");
    FAIL() << "no exception";
  } catch (const ModelLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.xml"), std::string::npos) << e.what();
  }
}

TEST_F(SceneLoad, BrokenModelErrorNamesFileLineAndMujocoMessage) {
  const std::string xml = "<mujoco>\n<worldbody>\n<geom type=\"box\" sise=\"1 1 1\"/>\n</worldbody>\n</mujoco>\n";
  try {
    (void)Model::fromXmlString(xml, "broken.xml");
    FAIL() << "no exception";
  } catch (const ModelLoadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("line 3"), std::string::npos) << what;
    EXPECT_NE(what.find("sise"), std::string::npos) << what;
  }
}

TEST_F(SceneLoad, UnknownNameThrowsNameError) {
  const Model model = Model::scene("stacking");
  EXPECT_THROW((void)model.bodyId("purpleB"), NameError);
  const World world(model);
  EXPECT_THROW((void)world.bodyPose("purpleB"), NameError);
}

}  // namespace
}  // namespace octamp::sim
