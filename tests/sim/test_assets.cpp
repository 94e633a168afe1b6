// Generated visual meshes load through assimp with the same bounding boxes as the collision
// geoms; user meshes in other formats (PLY, OBJ) import too.

#include <fstream>
#include <numbers>

#include "sim/assets/mesh.hpp"
#include "sim/world/world.hpp"
#include "tests/scratch_path.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using Assets = testing::MujocoWarningsFail;

std::filesystem::path meshPath(const char* name) { return dataDir() / "models" / "meshes" / name; }

TEST_F(Assets, GeneratedContainerMeshesBoundTheCollisionGeoms) {
  const Model model = Model::scene("pouring");
  const World world(model);
  const std::vector<std::pair<const char*, const char*>> pairs{{"bottle.stl", "bottle"}, {"cup.stl", "whiteC"}};
  for (const auto& [file, body] : pairs) {
    const TriangleMesh mesh = importMesh(meshPath(file));
    const AlignedBox visual = mesh.bounds();
    const AlignedBox physical = world.localBoundingBox(body);
    EXPECT_LT((visual.min() - physical.min()).norm(), 1e-3) << file;
    EXPECT_LT((visual.max() - physical.max()).norm(), 1e-3) << file;
    EXPECT_GT(mesh.volume(), 0.0) << file << " faces point inwards";
  }
}

TEST_F(Assets, RevolvedCupHasTheVolumeOfItsWallsAndBottom) {
  using P = Eigen::Vector2d;
  const TriangleMesh cup = revolve({P(0, 0), P(0.037, 0), P(0.037, 0.09), P(0.032, 0.09), P(0.032, 0.006), P(0, 0.006)}, 256);
  const double exact = std::numbers::pi * (0.037 * 0.037 * 0.09 - 0.032 * 0.032 * 0.084);
  EXPECT_NEAR(cup.volume(), exact, 0.002 * exact);
}

TEST_F(Assets, StlRoundTripsThroughAssimp) {
  const TriangleMesh shell = linkShell(0.05, 0.0, 0.2);
  const std::filesystem::path path = octamp::test::scratch_path("shell.stl");
  writeBinaryStl(shell, path);
  const TriangleMesh back = importMesh(path);
  EXPECT_EQ(back.faces.size(), shell.faces.size());
  EXPECT_LT((back.bounds().max() - Eigen::Vector3d(0.05, 0.05, 0.25)).norm(), 1e-6);
  std::filesystem::remove(path);
}

TEST_F(Assets, ImportsUserMeshesInOtherFormats) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  {
    std::ofstream ply(dir / "octamp_test.ply");
    ply << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0\n0.1 0 0\n0 0.2 0\n0 0 0.3\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    std::ofstream obj(dir / "octamp_test.obj");
    obj << "v 0 0 0\nv 0.1 0 0\nv 0 0.2 0\nv 0 0 0.3\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  }
  for (const char* name : {"octamp_test.ply", "octamp_test.obj"}) {
    const TriangleMesh mesh = importMesh(dir / name);
    EXPECT_EQ(mesh.faces.size(), 4u) << name;
    EXPECT_LT((mesh.bounds().max() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-6) << name;
    std::filesystem::remove(dir / name);
  }
}

TEST_F(Assets, UserMeshConvertsToAnStlMujocoLoads) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  {
    std::ofstream ply(dir / "octamp_test_user.ply");
    ply << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0\n0.1 0 0\n0 0.2 0\n0 0 0.3\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  }
  const AlignedBox box = convertToStl(dir / "octamp_test_user.ply", dir / "octamp_test_user.stl");
  EXPECT_LT((box.max() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-6);
  const std::string xml = "<mujoco><asset><mesh name=\"m\" file=\"" + (dir / "octamp_test_user.stl").string() +
                          "\"/></asset><worldbody><body><freejoint/><geom type=\"mesh\" mesh=\"m\"/></body>"
                          "</worldbody></mujoco>";
  const std::filesystem::path scene = dir / "octamp_test_user.xml";
  std::ofstream(scene) << xml;
  const Model model = Model::fromFile(scene);
  EXPECT_EQ(model.raw()->nmesh, 1);
  for (const char* f : {"octamp_test_user.ply", "octamp_test_user.stl", "octamp_test_user.xml"}) std::filesystem::remove(dir / f);
}

TEST_F(Assets, ImportErrorNamesTheFile) {
  try {
    (void)importMesh("/nonexistent/mesh.ply");
    FAIL() << "no exception";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/mesh.ply"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace octamp::sim
