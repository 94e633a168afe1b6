// Generated visual meshes load through assimp with the same bounding boxes as the collision
// geoms; user meshes in other formats (PLY, OBJ) import too.

#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/installation/data_location.hpp"
#include "sim/assets/mesh.hpp"
#include "sim/world/world.hpp"
#include "tests/scratch_path.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace octamp::sim {
namespace {

using Assets = testing::MujocoWarningsFail;

std::filesystem::path meshPath(const char* name) { return octamp::installation::data_dir() / "models" / "meshes" / name; }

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

/// An empty directory of the running test's own, removed again by the caller.
std::filesystem::path scratchDir() {
  const std::filesystem::path dir = octamp::test::scratch_path("meshes");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// One tetrahedron with corners (0,0,0), (0.1,0,0), (0,0.2,0), (0,0,0.3), in four formats.
const char* const kTetraPly =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n0.1 0 0\n0 0.2 0\n0 0 0.3\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const char* const kTetraObj = "v 0 0 0\nv 0.1 0 0\nv 0 0.2 0\nv 0 0 0.3\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
// declared Z_UP, as a Z-up tool writes it: must come in unrotated
const char* const kTetraDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tet" name="tet">
      <mesh>
        <source id="tet-pos">
          <float_array id="tet-pos-array" count="12">0 0 0 0.1 0 0 0 0.2 0 0 0 0.3</float_array>
          <technique_common><accessor source="#tet-pos-array" count="4" stride="3">
            <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
          </accessor></technique_common>
        </source>
        <vertices id="tet-vtx"><input semantic="POSITION" source="#tet-pos"/></vertices>
        <triangles count="4"><input semantic="VERTEX" source="#tet-vtx" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="n"><instance_geometry url="#tet"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>)";
// glTF 2.0 with the vertex and index buffer embedded as a data URI
const char* const kTetraGltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}], "buffers": [{"byteLength": 72, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAzczMPQAAAAAAAAAAAAAAAM3MTD4AAAAAAAAAAAAAAACamZk+AAACAAEAAAABAAMAAAADAAIAAQACAAMA"}], "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 24}], "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [0.1, 0.2, 0.3]}, {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]})";

TEST_F(Assets, ImportsUserMeshesInOtherFormats) {
  const std::filesystem::path dir = scratchDir();
  const std::vector<std::pair<std::string, const char*>> files{
      {"tetra.ply", kTetraPly}, {"tetra.obj", kTetraObj}, {"tetra.dae", kTetraDae}, {"tetra.gltf", kTetraGltf}};
  for (const auto& [name, text] : files) {
    std::ofstream(dir / name) << text;
    const TriangleMesh mesh = importMesh(dir / name);
    EXPECT_EQ(mesh.faces.size(), 4u) << name;
    EXPECT_LT(mesh.bounds().min().norm(), 1e-6) << name;
    // the same corners in every format: no axis swapped, no unit scaled
    EXPECT_LT((mesh.bounds().max() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-6)
        << name << ": max corner " << mesh.bounds().max().transpose();
  }
  std::filesystem::remove_all(dir);
}

TEST_F(Assets, ColladaUnitsBecomeMetres) {
  // the same tetrahedron written in centimetres, declared so: its corners come in metres
  const std::filesystem::path dir = scratchDir();
  std::string text = kTetraDae;
  const std::string metre = R"(<unit name="meter" meter="1"/>)";
  text.replace(text.find(metre), metre.size(), R"(<unit name="centimeter" meter="0.01"/>)");
  std::ofstream(dir / "tetra_cm.dae") << text;
  const TriangleMesh mesh = importMesh(dir / "tetra_cm.dae");
  EXPECT_LT((mesh.bounds().max() - Eigen::Vector3d(0.001, 0.002, 0.003)).norm(), 1e-9)
      << "max corner " << mesh.bounds().max().transpose();
  std::filesystem::remove_all(dir);
}

TEST_F(Assets, UserMeshConvertsToAnStlMujocoLoads) {
  const std::filesystem::path dir = scratchDir();
  std::ofstream(dir / "user.ply") << kTetraPly;
  const AlignedBox box = convertToStl(dir / "user.ply", dir / "user.stl");
  EXPECT_LT((box.max() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-6);
  const std::string xml = "<mujoco><asset><mesh name=\"m\" file=\"" + (dir / "user.stl").string() +
                          "\"/></asset><worldbody><body><freejoint/><geom type=\"mesh\" mesh=\"m\"/></body>"
                          "</worldbody></mujoco>";
  const std::filesystem::path scene = dir / "user.xml";
  std::ofstream(scene) << xml;
  const Model model = Model::fromFile(scene);
  EXPECT_EQ(model.raw()->nmesh, 1);
  std::filesystem::remove_all(dir);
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
