// Rewrites models/objects/water.xml with the beads settled at rest in the bottle of the pouring
// scene, so the scene file starts in equilibrium (nothing moves by more than 1 mm when loaded).
// The bead count and radius are taken from the current file; run after changing the bottle:
//   settle_water [path/to/water.xml]

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "core/installation/data_location.hpp"
#include "sim/control/robot.hpp"
#include "sim/world/error.hpp"
#include "sim/world/water.hpp"

int main(int argc, char** argv) {
  using namespace octamp::sim;
  CLI::App app{"Rewrites the water beads' file with the beads settled at rest in the pouring scene's bottle"};
  std::string file;
  app.add_option("water_xml", file, "file to write (default <data>/models/objects/water.xml)");
  CLI11_PARSE(app, argc, argv);
  try {
    const Model model = Model::scene("pouring");
    World world(model);
    Robot robot(model);
    setArmConfiguration(world, robot.arm().layout(), robot.arm().config().posture);
    const Water water(model);
    water.fill(world, "bottle");
    robot.wait(world, 4.0);
    if (water.countInside(world, "bottle") != water.count()) {
      std::cerr << "settle_water: beads escaped the bottle\n";
      return 1;
    }
    const std::string path = !file.empty() ? file : (octamp::installation::data_dir() / "models/objects/water.xml").string();
    std::ofstream out(path);
    out << "<!-- " << water.count() << " water beads of radius " << water.beadRadius()
        << " m (1000 kg/m^3) at rest in the bottle at its\n"
           "     default place in scenes/pouring.xml. Written by experiments/sim_bench/settle_water;\n"
           "     octamp::sim::Water::fill puts them into any container. Each bead slides on three axes\n"
           "     and never turns: a frictionless sphere does not need to, and it halves the dofs. -->\n"
           "<mujoco>\n";
    char line[512];
    for (int k = 0; k < water.count(); ++k) {
      const Eigen::Vector3d p = world.bodyPose(water.bodies()[static_cast<std::size_t>(k)]).position;
      std::snprintf(line, sizeof line,
                    "  <body name=\"water%d\" pos=\"%.6f %.6f %.6f\"><joint name=\"water%d_x\" class=\"water\" "
                    "axis=\"1 0 0\"/><joint name=\"water%d_y\" class=\"water\" axis=\"0 1 0\"/><joint "
                    "name=\"water%d_z\" class=\"water\" axis=\"0 0 1\"/><geom name=\"water%d\" class=\"water\" "
                    "size=\"%g\"/></body>\n",
                    k, p.x(), p.y(), p.z(), k, k, k, k, water.beadRadius());
      out << line;
    }
    out << "</mujoco>\n";
    std::cout << "wrote " << path << "\n";
  } catch (const SimError& e) {
    std::cerr << "settle_water: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
