// Generates the project's visual meshes into models/meshes/ (binary STL): bottle and cups as
// surfaces of revolution matching their collision geoms, and shells for the arm links matching
// their capsules. Run after changing scripts/gen_containers.py or models/robot/lwr4_arm.xml:
//   make_meshes [output_dir]

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "core/installation/data_location.hpp"
#include "sim/assets/mesh.hpp"
#include "sim/world/model.hpp"

int main(int argc, char** argv) {
  using namespace octamp::sim;
  using P = Eigen::Vector2d;
  CLI::App app{"Generates the project's visual meshes (binary STL): bottle, cups and arm-link shells"};
  std::string folder;
  app.add_option("output_dir", folder, "folder to write (default <data>/models/meshes)");
  CLI11_PARSE(app, argc, argv);
  const std::filesystem::path out = !folder.empty() ? std::filesystem::path(folder) : octamp::installation::data_dir() / "models" / "meshes";
  try {
    std::filesystem::create_directories(out);
    // bottle: 4 cm radius, walls to 15 cm, conical neck to a 2 cm mouth at 20 cm, 5 mm walls
    const TriangleMesh bottle = revolve({P(0, 0), P(0.04, 0), P(0.04, 0.15), P(0.025, 0.2), P(0.02, 0.2),
                                         P(0.035, 0.15), P(0.035, 0.006), P(0, 0.006)});
    // cup: 3.7 cm radius, 9 cm tall, open top, 5 mm walls, 6 mm bottom
    const TriangleMesh cup = revolve({P(0, 0), P(0.037, 0), P(0.037, 0.09), P(0.032, 0.09), P(0.032, 0.006),
                                      P(0, 0.006)});
    writeBinaryStl(bottle, out / "bottle.stl");
    writeBinaryStl(cup, out / "cup.stl");
    // arm link shells around the collision capsules of lwr4_arm.xml (radius, from, to)
    struct Shell {
      const char* name;
      double radius, z0, z1;
    };
    for (const Shell& s : {Shell{"lwr_link1", 0.062, 0.03, 0.20}, Shell{"lwr_link2", 0.062, 0.0, 0.20},
                           Shell{"lwr_link3", 0.057, 0.03, 0.20}, Shell{"lwr_link4", 0.057, 0.0, 0.20},
                           Shell{"lwr_link5", 0.052, 0.03, 0.17}, Shell{"lwr_link6", 0.057, 0.0, 0.0}}) {
      writeBinaryStl(linkShell(s.radius, s.z0, s.z1), out / (std::string(s.name) + ".stl"));
    }
    std::printf("wrote meshes to %s\n", out.string().c_str());
  } catch (const SimError& e) {
    std::fprintf(stderr, "make_meshes: %s\n", e.what());
    return 1;
  }
  return 0;
}
