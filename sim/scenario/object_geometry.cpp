#include "sim/scenario/object_geometry.hpp"

#include <algorithm>

#include "sim/world/error.hpp"

namespace octamp::sim {

ObjectGeometry objectGeometry(const World& world, int body) {
  const std::vector<AlignedBox> geoms = world.localGeomBoxes(body);
  if (geoms.empty()) throw SimError("body " + std::to_string(body) + " has no collision geom to measure");
  AlignedBox all;
  const AlignedBox* lowest = &geoms.front();
  for (const AlignedBox& g : geoms) {
    all.extend(g);
    if (g.min().z() < lowest->min().z()) lowest = &g;
  }
  ObjectGeometry out;
  out.height = all.max().z() - all.min().z();
  out.radius = 0.5 * std::max(all.sizes().x(), all.sizes().y());
  out.floor = lowest->max().z() - lowest->min().z();
  return out;
}

}  // namespace octamp::sim
