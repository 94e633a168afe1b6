#include "sim/assets/urdf_kinematics.hpp"

#include <fstream>
#include <sstream>

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

namespace octamp::sim {

namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

}  // namespace

UrdfChain::UrdfChain(const std::filesystem::path& path, const std::string& root, const std::string& tip) {
  std::ifstream in(path);
  if (!in) {
    throw UrdfError(path.string() + ": cannot open URDF");
  }
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model) {
    throw UrdfError(path.string() + ": urdfdom could not parse the file");
  }
  // walk up from the tip, then reverse into root-to-tip order
  std::vector<UrdfJoint> reversed;
  urdf::LinkConstSharedPtr link = model->getLink(tip);
  if (!link) {
    throw UrdfError(path.string() + ": no link '" + tip + "'");
  }
  while (link->name != root) {
    const urdf::JointSharedPtr joint = link->parent_joint;
    if (!joint) {
      throw UrdfError(path.string() + ": link '" + tip + "' does not descend from '" + root + "'");
    }
    UrdfJoint j;
    j.name = joint->name;
    j.origin = toIsometry(joint->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
    if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
      j.revolute = true;
      if (joint->limits) {
        j.lower = joint->limits->lower;
        j.upper = joint->limits->upper;
      }
    } else if (joint->type == urdf::Joint::FIXED) {
      j.revolute = false;
    } else {
      throw UrdfError(path.string() + ": joint '" + joint->name + "' is neither revolute nor fixed");
    }
    reversed.push_back(j);
    link = model->getLink(joint->parent_link_name);
  }
  joints_.assign(reversed.rbegin(), reversed.rend());
  for (const UrdfJoint& j : joints_) {
    dof_ += j.revolute ? 1 : 0;
  }
}

Eigen::Isometry3d UrdfChain::forward(const std::vector<double>& q) const {
  if (static_cast<int>(q.size()) != dof_) {
    throw UrdfError("UrdfChain::forward: " + std::to_string(q.size()) + " values for " + std::to_string(dof_) +
                    " joints");
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  std::size_t k = 0;
  for (const UrdfJoint& j : joints_) {
    t = t * j.origin;
    if (j.revolute) {
      t = t * Eigen::AngleAxisd(q[k++], j.axis);
    }
  }
  return t;
}

}  // namespace octamp::sim
