#include "sim/scenario/shape_classes.hpp"

#include <cmath>
#include <vector>

namespace octamp::sim {

namespace {

struct Measured {
  std::string name;
  std::string type;
  std::vector<double> sizes;
};

struct ShapeClass {
  std::string type;
  std::vector<double> sizes;  // the first member's
  std::vector<std::string> members;
};

bool agree(const std::vector<double>& a, const std::vector<double>& b, double tolerance) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > tolerance) return false;
  return true;
}

}  // namespace

std::map<std::string, std::string> shapeClasses(const TaskScene& scene, double tolerance) {
  std::vector<Measured> things;
  for (const auto& o : scene.spec().objects) {
    const ObjectGeometry& g = scene.geometry(o.name);
    things.push_back({o.name, o.type, {g.height, g.radius, g.floor}});
  }
  for (const auto& p : scene.spec().table_parts) {
    const Eigen::Vector2d extent = scene.partRegion(p).region.sizes();
    things.push_back({p, "tablepart", {extent.x(), extent.y()}});
  }
  std::vector<ShapeClass> classes;
  for (const Measured& m : things) {
    ShapeClass* home = nullptr;
    for (ShapeClass& c : classes)
      if (c.type == m.type && agree(c.sizes, m.sizes, tolerance)) {
        home = &c;
        break;
      }
    if (home == nullptr) home = &classes.emplace_back(ShapeClass{m.type, m.sizes, {}});
    home->members.push_back(m.name);
  }
  std::map<std::string, int> shared_of_type;
  for (const ShapeClass& c : classes)
    if (c.members.size() > 1) ++shared_of_type[c.type];
  std::map<std::string, int> numbered;
  std::map<std::string, std::string> out;
  for (const ShapeClass& c : classes) {
    if (c.members.size() < 2) continue;
    const std::string name =
        shared_of_type[c.type] == 1 ? c.type : c.type + "-" + std::to_string(++numbered[c.type]);
    for (const auto& member : c.members) out[member] = name;
  }
  return out;
}

}  // namespace octamp::sim
