#pragma once
// An object's size as the scene's model has it: what the teacher sees of a cup, a bottle or a
// box before it takes hold of it, so that its grasps and set-downs follow a changed scene.

#include "sim/world/world.hpp"

namespace octamp::sim {

/// A body's dimensions from its collision geoms, in its own frame.
struct ObjectGeometry {
  double height = 0.0;  ///< m, from its lowest to its highest collision point
  double radius = 0.0;  ///< m, half its larger horizontal extent
  double floor = 0.0;   ///< m, the height of its lowest collision geom (a vessel's floor plate)
};

/// The geometry of `body` in `world`'s model. @throws SimError when the body has no collision geom.
[[nodiscard]] ObjectGeometry objectGeometry(const World& world, int body);

}  // namespace octamp::sim
