#include "sim/control/arm_kinematics.hpp"

#include <cstring>

#include <Eigen/Geometry>

#include "core/installation/data_location.hpp"
#include "sim/world/error.hpp"
#include "sim/world/mujoco_errors.hpp"

namespace octamp::sim {

namespace {

std::shared_ptr<const Model> robotOnlyModel() {
  // compiled once per process; every controller of every scene shares it read-only
  static const std::shared_ptr<const Model> model = std::make_shared<const Model>(
      Model::fromFile(installation::data_dir() / "models" / "robot" / "lwr4_kinematics.xml"));
  return model;
}

template <typename T>
bool same(const T* a, int ia, const T* b, int ib, int n) {
  return std::memcmp(a + static_cast<std::ptrdiff_t>(ia) * n, b + static_cast<std::ptrdiff_t>(ib) * n,
                     sizeof(T) * static_cast<std::size_t>(n)) == 0;
}

// the bodies of the subtree rooted at `root`, in id order (MuJoCo numbers a subtree after its root)
std::vector<int> subtree(const mjModel* m, int root) {
  std::vector<int> out;
  for (int b = root; b < m->nbody; ++b) {
    int a = b;
    while (a > root) a = m->body_parentid[a];
    if (a == root) out.push_back(b);
  }
  return out;
}

}  // namespace

Pose tcpFromSite(const mjData* d, int s) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = d->site_xmat[9 * s + 3 * i + j];
  return {Eigen::Vector3d(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]),
          Eigen::Quaterniond(r).normalized()};
}

std::optional<ArmKinematics> ArmKinematics::matching(const Model& scene, const ArmLayout& scene_layout) {
  std::shared_ptr<const Model> robot = robotOnlyModel();
  const mjModel* a = scene.raw();
  const mjModel* b = robot->raw();
  const ArmLayout robot_layout = ArmLayout::find(*robot);
  // the base must stand in the world in both: a base on a moving parent would move the arm
  if (a->body_parentid[scene_layout.base_body] != 0 || b->body_parentid[robot_layout.base_body] != 0) return std::nullopt;
  const std::vector<int> sa = subtree(a, scene_layout.base_body), sb = subtree(b, robot_layout.base_body);
  if (sa.size() != sb.size()) return std::nullopt;
  std::vector<int> to_robot(static_cast<std::size_t>(a->nbody), -1);
  for (std::size_t k = 0; k < sa.size(); ++k) to_robot[static_cast<std::size_t>(sa[k])] = sb[k];
  std::vector<std::pair<int, int>> other_qpos;
  for (std::size_t k = 0; k < sa.size(); ++k) {
    const int x = sa[k], y = sb[k];
    const int px = a->body_parentid[x], py = b->body_parentid[y];
    if (x != scene_layout.base_body && to_robot[static_cast<std::size_t>(px)] != py) return std::nullopt;
    if (!same(a->body_pos, x, b->body_pos, y, 3) || !same(a->body_quat, x, b->body_quat, y, 4) ||
        !same(a->body_ipos, x, b->body_ipos, y, 3) || !same(a->body_iquat, x, b->body_iquat, y, 4) ||
        !same(a->body_mass, x, b->body_mass, y, 1) || !same(a->body_inertia, x, b->body_inertia, y, 3) ||
        !same(a->body_sameframe, x, b->body_sameframe, y, 1) || a->body_jntnum[x] != b->body_jntnum[y] ||
        a->body_dofnum[x] != b->body_dofnum[y])
      return std::nullopt;
    for (int j = 0; j < a->body_jntnum[x]; ++j) {
      const int jx = a->body_jntadr[x] + j, jy = b->body_jntadr[y] + j;
      if (a->jnt_type[jx] != b->jnt_type[jy] || !same(a->jnt_pos, jx, b->jnt_pos, jy, 3) ||
          !same(a->jnt_axis, jx, b->jnt_axis, jy, 3))
        return std::nullopt;
      if (a->jnt_type[jx] != mjJNT_HINGE && a->jnt_type[jx] != mjJNT_SLIDE) return std::nullopt;
      if (!same(a->qpos0, a->jnt_qposadr[jx], b->qpos0, b->jnt_qposadr[jy], 1)) return std::nullopt;
      bool arm = false;
      for (int i = 0; i < kArmJoints; ++i) arm = arm || scene_layout.joint[i] == jx;
      if (!arm) other_qpos.emplace_back(a->jnt_qposadr[jx], b->jnt_qposadr[jy]);
    }
  }
  const int tx = scene_layout.tcp_site, ty = robot_layout.tcp_site;
  if (to_robot[static_cast<std::size_t>(a->site_bodyid[tx])] != b->site_bodyid[ty] || !same(a->site_pos, tx, b->site_pos, ty, 3) ||
      !same(a->site_quat, tx, b->site_quat, ty, 4) || !same(a->site_sameframe, tx, b->site_sameframe, ty, 1))
    return std::nullopt;
  for (int i = 0; i < kArmJoints; ++i)
    if (to_robot[static_cast<std::size_t>(a->jnt_bodyid[scene_layout.joint[i]])] != b->jnt_bodyid[robot_layout.joint[i]])
      return std::nullopt;
  return ArmKinematics(std::move(robot), std::move(other_qpos));
}

ArmKinematics::ArmKinematics(std::shared_ptr<const Model> model, std::vector<std::pair<int, int>> other_qpos)
    : model_(std::move(model)),
      layout_(ArmLayout::find(*model_)),
      scratch_(*model_),
      other_qpos_(std::move(other_qpos)),
      jacp_(3, model_->raw()->nv),
      jacr_(3, model_->raw()->nv) {
  if (!scratch_) throw SimError(model_->source() + ": mj_makeData failed for the IK scratch data");
}

void ArmKinematics::takeOtherJoints(const mjData* d) {
  for (const auto& [from, to] : other_qpos_) scratch_.get()->qpos[to] = d->qpos[from];
}

Pose armForwardKinematics(const mjModel* m, mjData* d, const ArmLayout& layout, const JointVector& q,
                          Eigen::Matrix<double, 6, kArmJoints>* jacobian, JacobianRows& jacp, JacobianRows& jacr) {
  for (int i = 0; i < kArmJoints; ++i) d->qpos[layout.qpos[i]] = q[i];
  callMuJoCo("the arm's kinematics scratch data", "mj_kinematics", d, [m, d] { mj_kinematics(m, d); });
  const Pose pose = tcpFromSite(d, layout.tcp_site);
  if (jacobian != nullptr) {
    double* const p = jacp.data();
    double* const r = jacr.data();
    const int site = layout.tcp_site;
    callMuJoCo("the arm's kinematics scratch data", "mj_jacSite", d, [m, d, p, r, site] {
      mj_comPos(m, d);
      mj_jacSite(m, d, p, r, site);
    });
    for (int i = 0; i < kArmJoints; ++i) {
      jacobian->block<3, 1>(0, i) = jacp.col(layout.dof[i]);
      jacobian->block<3, 1>(3, i) = jacr.col(layout.dof[i]);
    }
  }
  return pose;
}

Pose ArmKinematics::tcp(const JointVector& q, Eigen::Matrix<double, 6, kArmJoints>* jacobian) {
  return armForwardKinematics(model_->raw(), scratch_.get(), layout_, q, jacobian, jacp_, jacr_);
}

}  // namespace octamp::sim
