#pragma once
// Water as rigid beads: which container holds how many, and filling a container.

#include <string_view>
#include <vector>

#include "sim/world/world.hpp"

namespace octamp::sim {

/// The free space inside a hollow container, in the container's own frame (+z out of its top).
struct Cavity {
  double inner_radius = 0.0;  // metres, from the axis to the inside of the walls
  double floor = 0.0;         // height of the inner bottom
  double top = 0.0;           // height of the opening (rim)
};

/// Cavity of the container body `name`, read from its generated geoms (<name>_wall0, _bottom,
/// _rim). @throws NameError when the body is not a container.
[[nodiscard]] Cavity containerCavity(const Model& model, std::string_view name);

/// The water beads of a scene (bodies water0, water1, ... each on three slide joints).
class Water {
 public:
  /// Finds the beads; a scene without water gives an empty Water.
  explicit Water(const Model& model);

  [[nodiscard]] int count() const noexcept { return static_cast<int>(bodies_.size()); }
  [[nodiscard]] double beadRadius() const noexcept { return radius_; }
  [[nodiscard]] const std::vector<int>& bodies() const noexcept { return bodies_; }

  /// Beads whose centre lies inside the container's cavity.
  [[nodiscard]] int countInside(const World& world, std::string_view container) const;
  /// Beads below the given height (spilled to the floor or table).
  [[nodiscard]] int countBelow(const World& world, double z) const;
  /// Places every bead at rest on a lattice inside the container, from its floor upwards.
  /// @throws SimError when the cavity cannot take them all.
  void fill(World& world, std::string_view container) const;

 private:
  const Model* model_;
  std::vector<int> bodies_;
  std::vector<int> qpos_;  // address of each bead's x slide joint; y and z follow
  std::vector<int> dof_;
  double radius_ = 0.0;
};

}  // namespace octamp::sim
