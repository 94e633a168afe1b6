#include "sim/world/water.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/world/error.hpp"

namespace octamp::sim {

Cavity containerCavity(const Model& model, std::string_view name) {
  const mjModel* m = model.raw();
  const std::string n(name);
  const int wall = model.findId(mjOBJ_GEOM, n + "_wall0");
  const int bottom = model.findId(mjOBJ_GEOM, n + "_bottom");
  const int rim = model.findId(mjOBJ_GEOM, n + "_rim");
  if (wall < 0 || bottom < 0 || rim < 0) {
    throw NameError(model.source() + ": '" + n + "' is not a container (needs geoms " + n +
                    "_wall0, _bottom, _rim)");
  }
  Cavity c;
  // wall0 sits on the +x axis: its inner face is its centre minus half its thickness
  c.inner_radius = m->geom_pos[3 * wall] - m->geom_size[3 * wall];
  c.floor = m->geom_pos[3 * bottom + 2] + m->geom_size[3 * bottom + 2];
  c.top = m->geom_pos[3 * rim + 2] + m->geom_size[3 * rim + 2];
  return c;
}

Water::Water(const Model& model) : model_(&model) {
  const mjModel* m = model.raw();
  for (int k = 0;; ++k) {
    const int b = model.findId(mjOBJ_BODY, "water" + std::to_string(k));
    if (b < 0) {
      break;
    }
    if (m->body_jntnum[b] != 3) {
      throw NameError(model.source() + ": water bead water" + std::to_string(k) +
                      " needs three slide joints");
    }
    bodies_.push_back(b);
    qpos_.push_back(m->jnt_qposadr[m->body_jntadr[b]]);
    dof_.push_back(m->jnt_dofadr[m->body_jntadr[b]]);
    radius_ = m->geom_size[3 * m->body_geomadr[b]];
  }
}

int Water::countInside(const World& world, std::string_view container) const {
  if (bodies_.empty()) {
    return 0;
  }
  const Cavity cavity = containerCavity(*model_, container);
  const Eigen::Isometry3d world_T_c = toIsometry(world.bodyPose(container));
  const Eigen::Isometry3d c_T_world = world_T_c.inverse();
  int inside = 0;
  for (const int b : bodies_) {
    const Eigen::Vector3d p = c_T_world * world.bodyPose(b).position;
    if (p.head<2>().norm() < cavity.inner_radius && p.z() > cavity.floor - radius_ &&
        p.z() < cavity.top) {
      ++inside;
    }
  }
  return inside;
}

int Water::countBelow(const World& world, double z) const {
  return static_cast<int>(std::count_if(bodies_.begin(), bodies_.end(), [&](int b) {
    return world.bodyPose(b).position.z() < z;
  }));
}

void Water::fill(World& world, std::string_view container) const {
  if (bodies_.empty()) {
    return;
  }
  const Cavity cavity = containerCavity(*model_, container);
  const Eigen::Isometry3d world_T_c = toIsometry(world.bodyPose(container));
  // square lattice a little looser than touching, so the beads settle without jumping
  const double spacing = 2.0 * radius_ + 0.0012;
  const double reach = cavity.inner_radius - radius_ - 0.0005;
  std::vector<Eigen::Vector2d> cells;
  const int n = static_cast<int>(std::floor(reach / spacing));
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const Eigen::Vector2d cell(i * spacing, j * spacing);
      if (cell.norm() <= reach) {
        cells.push_back(cell);
      }
    }
  }
  const int layers = (count() + static_cast<int>(cells.size()) - 1) / static_cast<int>(cells.size());
  if (cavity.floor + radius_ + layers * spacing > cavity.top) {
    throw SimError(model_->source() + ": " + std::to_string(count()) + " beads do not fit in '" +
                   std::string(container) + "'");
  }
  mjData* d = world.rawMutable();
  for (int k = 0; k < count(); ++k) {
    const int layer = k / static_cast<int>(cells.size());
    const Eigen::Vector2d& cell = cells[static_cast<std::size_t>(k) % cells.size()];
    const Eigen::Vector3d local(cell.x(), cell.y(),
                                cavity.floor + radius_ + 0.0005 + layer * spacing);
    // slide joints measure displacement from the bead's place in the model file
    const int b = bodies_[static_cast<std::size_t>(k)];
    const mjtNum* origin = world.rawModel()->body_pos + 3 * b;
    const Eigen::Vector3d target = world_T_c * local;
    for (int axis = 0; axis < 3; ++axis) {
      d->qpos[qpos_[static_cast<std::size_t>(k)] + axis] = target[axis] - origin[axis];
      d->qvel[dof_[static_cast<std::size_t>(k)] + axis] = 0.0;
    }
  }
  world.forward();
}

}  // namespace octamp::sim
