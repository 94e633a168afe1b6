#include "sim/world/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "core/installation/interruption.hpp"
#include "core/profiling/time_ledger.hpp"
#include "sim/world/error.hpp"
#include "sim/world/mujoco_errors.hpp"

namespace octamp::sim {

namespace {

template <typename T>
std::vector<double> copyOf(const T* values, int count) {
  return std::vector<double>(values, values + count);
}

void copyInto(const std::vector<double>& from, mjtNum* to, int count, const char* what) {
  if (static_cast<int>(from.size()) != count) {
    throw SimError(std::string("restoreState: ") + what + " has " + std::to_string(from.size()) +
                   " values, the model needs " + std::to_string(count));
  }
  std::copy(from.begin(), from.end(), to);
}

const char* warningName(int w) {
  switch (w) {
    case mjWARN_INERTIA: return "singular inertia";
    case mjWARN_CONTACTFULL: return "contact buffer full (raise <size nconmax>)";
    case mjWARN_CNSTRFULL: return "constraint buffer full (raise <size njmax>)";
    case mjWARN_VGEOMFULL: return "visual geom buffer full";
    case mjWARN_BADQPOS: return "bad number in qpos";
    case mjWARN_BADQVEL: return "bad number in qvel";
    case mjWARN_BADQACC: return "bad number in qacc (the simulation diverged)";
    case mjWARN_BADCTRL: return "bad number in ctrl";
    default: return "warning";
  }
}

// half extents of a geom's own bounding box, in the geom frame
Eigen::Vector3d geomHalfExtents(const mjModel* m, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return Eigen::Vector3d::Constant(s[0]);
    case mjGEOM_CAPSULE: return {s[0], s[0], s[1] + s[0]};
    case mjGEOM_CYLINDER: return {s[0], s[0], s[1]};
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID: return {s[0], s[1], s[2]};
    default: return Eigen::Vector3d::Constant(m->geom_rbound[g]);
  }
}

Eigen::Quaterniond toQuat(const mjtNum* q) { return {q[0], q[1], q[2], q[3]}; }

// visual-only geoms do not take part in the physics the predicates read
bool isCollisionGeom(const mjModel* m, int g) {
  return !(m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) && m->geom_type[g] != mjGEOM_PLANE;
}

/// A geom's bounding box in its body's frame.
AlignedBox geomLocalBox(const mjModel* m, int g) {
  const Eigen::Vector3d half = geomHalfExtents(m, g);
  const Eigen::Vector3d centre(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
  const Eigen::Matrix3d r = toQuat(m->geom_quat + 4 * g).normalized().toRotationMatrix();
  AlignedBox box;  // starts empty
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
    box.extend(centre + r * half.cwiseProduct(sign));
  }
  return box;
}

}  // namespace

World::World(const Model& model) : model_(&model) {
  installMuJoCoHandlers();
  callMuJoCo(model.source(), "mj_makeData", nullptr, [&] { data_ = model.dataPool().make(); });
  if (!data_) {
    throw SimError(model.source() + ": mj_makeData failed (out of memory?)");
  }
  forward();
}

World World::clone() const {
  const profiling::Scope scope("copy world");
  MjDataPtr copy;
  callMuJoCo(model_->source(), "mj_copyData", nullptr, [&] { copy = model_->dataPool().copy(data_.get()); });
  if (!copy) {
    throw SimError(model_->source() + ": mj_copyData failed");
  }
  World out(*model_, std::move(copy));
  out.warnings_ = warnings_;
  return out;
}

template <typename Call>
void World::engine(const char* operation, Call&& call) {
  callMuJoCo(model_->source(), operation, data_.get(), std::forward<Call>(call), &warnings_);
}

void World::checkHealth() const {
  // every simulated step, rehearsals included, is a point where an embedding's Ctrl-C may stop
  installation::throw_if_interrupted();
  const mjData* d = data_.get();
  for (int w = 0; w < mjNWARNING; ++w) {
    if (w == mjWARN_VGEOMFULL || d->warning[w].number == 0) {
      continue;
    }
    std::ostringstream message;
    message << model_->source() << ": MuJoCo " << warningName(w) << " at t = " << d->time
            << " s (info " << d->warning[w].lastinfo << ")";
    throw DivergenceError(message.str());
  }
  // MuJoCo resets a diverged state itself; a NaN that slipped through is caught here
  for (int i = 0; i < rawModel()->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) {
      throw DivergenceError(model_->source() + ": non-finite qpos at t = " +
                            std::to_string(d->time) + " s");
    }
  }
}

void World::step(int n) {
  const mjModel* m = rawModel();
  mjData* d = data_.get();
  const profiling::Scope scope("mujoco step");
  for (int i = 0; i < n; ++i) {
    engine("mj_step", [m, d] { mj_step(m, d); });
    checkHealth();
  }
}

void World::stepBegin() {
  const mjModel* m = rawModel();
  mjData* d = data_.get();
  const profiling::Scope scope("mujoco step");
  engine("mj_step1", [m, d] { mj_step1(m, d); });
}

void World::stepEnd() {
  const mjModel* m = rawModel();
  mjData* d = data_.get();
  const profiling::Scope scope("mujoco step");
  engine("mj_step2", [m, d] { mj_step2(m, d); });
  checkHealth();
}

void World::reset(int key) {
  if (key >= 0) {
    if (key >= rawModel()->nkey) {
      throw SimError(model_->source() + ": no keyframe " + std::to_string(key));
    }
    mj_resetDataKeyframe(rawModel(), data_.get(), key);
  } else {
    mj_resetData(rawModel(), data_.get());
  }
  warnings_.clear();
  forward();
}

void World::forward() {
  const mjModel* m = rawModel();
  mjData* d = data_.get();
  engine("mj_forward", [m, d] { mj_forward(m, d); });
}

WorldState World::saveState() const {
  const mjModel* m = rawModel();
  const mjData* d = data_.get();
  WorldState s;
  s.time = d->time;
  s.qpos = copyOf(d->qpos, m->nq);
  s.qvel = copyOf(d->qvel, m->nv);
  s.act = copyOf(d->act, m->na);
  s.ctrl = copyOf(d->ctrl, m->nu);
  s.qacc_warmstart = copyOf(d->qacc_warmstart, m->nv);
  s.mocap_pos = copyOf(d->mocap_pos, 3 * m->nmocap);
  s.mocap_quat = copyOf(d->mocap_quat, 4 * m->nmocap);
  return s;
}

void World::restoreState(const WorldState& s) {
  const mjModel* m = rawModel();
  mjData* d = data_.get();
  // warnings belong to the run being replaced
  for (mjWarningStat& w : d->warning) {
    w = mjWarningStat{};
  }
  warnings_.clear();
  d->time = s.time;
  copyInto(s.qpos, d->qpos, m->nq, "qpos");
  copyInto(s.qvel, d->qvel, m->nv, "qvel");
  copyInto(s.act, d->act, m->na, "act");
  copyInto(s.ctrl, d->ctrl, m->nu, "ctrl");
  copyInto(s.qacc_warmstart, d->qacc_warmstart, m->nv, "qacc_warmstart");
  copyInto(s.mocap_pos, d->mocap_pos, 3 * m->nmocap, "mocap_pos");
  copyInto(s.mocap_quat, d->mocap_quat, 4 * m->nmocap, "mocap_quat");
  forward();
  // mj_forward renormalises free-joint quaternions in qpos and leaves its own solve as the warm
  // start; renormalising is not idempotent in the last bit, so both go back to the saved values
  // and the restored run continues bit for bit
  copyInto(s.qpos, d->qpos, m->nq, "qpos");
  copyInto(s.qacc_warmstart, d->qacc_warmstart, m->nv, "qacc_warmstart");
}

Pose World::bodyPose(int body) const {
  const mjData* d = data_.get();
  return Pose{Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]),
              toQuat(d->xquat + 4 * body).normalized()};
}

Pose World::sitePose(int site) const {
  const mjData* d = data_.get();
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r(i, j) = d->site_xmat[9 * site + 3 * i + j];
    }
  }
  return Pose{Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                              d->site_xpos[3 * site + 2]),
              Eigen::Quaterniond(r).normalized()};
}

Twist World::bodyVelocity(int body) const {
  std::array<mjtNum, 6> v{};
  // flg_local = 0: world-oriented, at the body's centre of mass (xipos), rotation first
  mj_objectVelocity(rawModel(), data_.get(), mjOBJ_BODY, body, v.data(), 0);
  return Twist{Eigen::Vector3d(v[3], v[4], v[5]), Eigen::Vector3d(v[0], v[1], v[2])};
}

void World::setBodyPose(std::string_view body, const Pose& pose) {
  const mjModel* m = rawModel();
  const int b = model_->bodyId(body);
  const int j = m->body_jntadr[b];
  if (m->body_jntnum[b] != 1 || m->jnt_type[j] != mjJNT_FREE) {
    throw NameError(model_->source() + ": body '" + std::string(body) + "' has no free joint");
  }
  mjtNum* q = data_->qpos + m->jnt_qposadr[j];
  const Eigen::Quaterniond o = pose.orientation.normalized();
  q[0] = pose.position.x();
  q[1] = pose.position.y();
  q[2] = pose.position.z();
  q[3] = o.w();
  q[4] = o.x();
  q[5] = o.y();
  q[6] = o.z();
  std::fill_n(data_->qvel + m->jnt_dofadr[j], 6, 0.0);
  forward();
}

std::vector<AlignedBox> World::localGeomBoxes(int body) const {
  const mjModel* m = rawModel();
  std::vector<AlignedBox> boxes;
  const int first = m->body_geomadr[body];
  for (int g = first; first >= 0 && g < first + m->body_geomnum[body]; ++g)
    if (isCollisionGeom(m, g)) boxes.push_back(geomLocalBox(m, g));
  return boxes;
}

AlignedBox World::localBoundingBox(int body) const {
  const mjModel* m = rawModel();
  AlignedBox box;  // starts empty
  const int first = m->body_geomadr[body];
  for (int g = first; first >= 0 && g < first + m->body_geomnum[body]; ++g)
    if (isCollisionGeom(m, g)) box.extend(geomLocalBox(m, g));
  return box;
}

AlignedBox World::worldBoundingBox(int body) const {
  const AlignedBox local = localBoundingBox(body);
  AlignedBox box;
  if (local.isEmpty()) {
    return box;
  }
  const Eigen::Isometry3d t = toIsometry(bodyPose(body));
  for (int corner = 0; corner < 8; ++corner) {
    box.extend(t * local.corner(static_cast<AlignedBox::CornerType>(corner)));
  }
  return box;
}

std::vector<Contact> World::contacts() const {
  const mjModel* m = rawModel();
  const mjData* d = data_.get();
  std::vector<Contact> out;
  out.reserve(static_cast<std::size_t>(d->ncon));
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.exclude != 0) {
      continue;
    }
    std::array<mjtNum, 6> force{};
    mj_contactForce(m, d, i, force.data());
    Contact k;
    k.geom1 = c.geom1;
    k.geom2 = c.geom2;
    k.body1 = m->geom_bodyid[c.geom1];
    k.body2 = m->geom_bodyid[c.geom2];
    k.position = Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
    k.normal = Eigen::Vector3d(c.frame[0], c.frame[1], c.frame[2]);
    k.depth = -c.dist;
    k.normal_force = std::max(0.0, force[0]);
    out.push_back(k);
  }
  return out;
}

bool World::inContact(int body_a, int body_b) const {
  const mjModel* m = rawModel();
  const mjData* d = data_.get();
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    if ((b1 == body_a && b2 == body_b) || (b1 == body_b && b2 == body_a)) {
      return true;
    }
  }
  return false;
}

std::vector<int> World::bodiesTouching(int body) const {
  const mjModel* m = rawModel();
  const mjData* d = data_.get();
  std::vector<int> out;
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    if (b1 == body) {
      out.push_back(b2);
    } else if (b2 == body) {
      out.push_back(b1);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::string> World::objectNames() const {
  const mjModel* m = rawModel();
  std::vector<std::string> out;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_jntnum[b] >= 1 && m->jnt_type[m->body_jntadr[b]] == mjJNT_FREE) {
      out.push_back(model_->bodyName(b));
    }
  }
  return out;
}

double World::maxSpeed() const {
  double v = 0.0;
  for (int i = 0; i < rawModel()->nv; ++i) {
    v = std::max(v, std::abs(data_->qvel[i]));
  }
  return v;
}

}  // namespace octamp::sim
