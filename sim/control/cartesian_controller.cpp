#include "sim/control/cartesian_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Cholesky>

#include "core/profiling/time_ledger.hpp"
#include "sim/world/error.hpp"
#include "sim/world/mujoco_errors.hpp"

namespace octamp::sim {

namespace {

// rotation vector (axis * angle) that turns `from` into `to`, world coordinates
Eigen::Vector3d rotationError(const Eigen::Quaterniond& to, const Eigen::Quaterniond& from) {
  Eigen::Quaterniond delta = to * from.conjugate();
  if (delta.w() < 0.0) {
    delta.coeffs() = -delta.coeffs();  // shortest way round
  }
  const Eigen::AngleAxisd aa(delta);
  return aa.axis() * aa.angle();
}

}  // namespace

const char* toString(MotionStatus status) {
  switch (status) {
    case MotionStatus::Moving: return "moving";
    case MotionStatus::Reached: return "reached";
    case MotionStatus::NotReachable: return "not reachable";
    case MotionStatus::Blocked: return "blocked";
  }
  return "?";
}

CartesianController::CartesianController(const Model& model, ControllerConfig config)
    : model_(&model),
      config_(config),
      layout_(ArmLayout::find(model)),
      scratch_(model),
      arm_kinematics_(ArmKinematics::matching(model, layout_)),
      jacp_(3, model.raw()->nv),
      jacr_(3, model.raw()->nv) {
  if (!scratch_) {
    throw SimError(model.source() + ": mj_makeData failed for the IK scratch data");
  }
  for (int i = 0; i < kArmJoints; ++i) {
    lower_[i] = std::max(layout_.lower[i], -config_.self_contact_range[i]);
    upper_[i] = std::min(layout_.upper[i], config_.self_contact_range[i]);
  }
  const mjModel* m = model.raw();
  on_robot_.assign(static_cast<std::size_t>(m->nbody), false);
  for (int b = 1; b < m->nbody; ++b) {
    for (int a = b; a > 0; a = m->body_parentid[a]) {
      if (a == layout_.base_body) on_robot_[static_cast<std::size_t>(b)] = true;
    }
  }
  std::vector<bool> checked(static_cast<std::size_t>(m->ngeom), false);
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    const int weld = m->body_weldid[b];
    const bool free_body = m->body_jntnum[weld] == 1 && m->jnt_type[m->body_jntadr[weld]] == mjJNT_FREE;
    checked[static_cast<std::size_t>(g)] = weld == 0 || free_body || on_robot_[static_cast<std::size_t>(b)];
  }
  check_model_ = model.collidingOnly(checked);
}

Pose CartesianController::kinematics(const JointVector& q,
                                     Eigen::Matrix<double, 6, kArmJoints>* jacobian) {
  if (arm_kinematics_) return arm_kinematics_->tcp(q, jacobian);
  return armForwardKinematics(model_->raw(), scratch_.get(), layout_, q, jacobian, jacp_, jacr_);
}

Pose CartesianController::forwardKinematics(const JointVector& q) { return kinematics(q, nullptr); }

void CartesianController::holdCurrent(const World& world) {
  const mjData* d = world.raw();
  for (int i = 0; i < kArmJoints; ++i) {
    q_ref_[i] = d->qpos[layout_.qpos[i]];
    qd_ref_[i] = 0.0;
  }
  reference_tcp_ = kinematics(q_ref_, nullptr);
  commanded_ = reference_tcp_;
  target_ = reference_tcp_;
  speed_ = 0.0;
  command_at_target_ = true;
  status_ = MotionStatus::Reached;
  blocked_for_ = 0.0;
  stalled_for_ = 0.0;
  stuck_for_ = 0.0;
  in_detour_ = false;
  initialised_ = true;
}

void CartesianController::setTarget(const Pose& world_T_tcp) {
  target_ = world_T_tcp;
  target_.orientation.normalize();
  if (status_ == MotionStatus::Blocked) {
    // the arm is held away from its reference: the new motion starts from where the arm really
    // is (taken at the next update), so it does not first snap back into the obstacle
    rebase_ = true;
    speed_ = 0.0;
  }
  beginMotion();
  status_ = MotionStatus::Moving;
  detour_tried_ = false;
  in_detour_ = false;
}

void CartesianController::beginMotion() {
  commanded_ = reference_tcp_;
  command_at_target_ = false;
  blocked_for_ = 0.0;
  stalled_for_ = 0.0;
  stuck_for_ = 0.0;
  best_residual_ = 1e9;
}

void CartesianController::setTarget(const Pose& world_T_frame, const Pose& frame_T_tcp) {
  setTarget(world_T_frame * frame_T_tcp);
}

void CartesianController::advanceCommand(double dt) {
  if (command_at_target_) {
    return;
  }
  const Eigen::Vector3d dp = target_.position - commanded_.position;
  const double angle = commanded_.orientation.angularDistance(target_.orientation);
  // one path length in metres: rotation counts at the ratio of the two speed limits
  const double ratio = config_.max_linear_speed / config_.max_angular_speed;
  const double remaining = std::max(dp.norm(), angle * ratio);
  // trapezoidal speed profile: accelerate, cruise, brake to stop at the target
  const double brake = std::sqrt(2.0 * config_.acceleration * remaining);
  speed_ = std::min({speed_ + config_.acceleration * dt, config_.max_linear_speed, brake});
  const double advance = std::max(speed_ * dt, 1e-6);
  if (remaining <= advance) {
    commanded_ = target_;
    command_at_target_ = true;
    speed_ = 0.0;
    return;
  }
  const double f = advance / remaining;
  commanded_.position += f * dp;
  commanded_.orientation = commanded_.orientation.slerp(f, target_.orientation).normalized();
}

void CartesianController::solveIkStep(double dt) {
  Eigen::Matrix<double, 6, kArmJoints> j;
  reference_tcp_ = kinematics(q_ref_, &j);
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = commanded_.position - reference_tcp_.position;
  e.tail<3>() = rotationError(commanded_.orientation, reference_tcp_.orientation);
  // the residual towards the final target decides reachability
  Eigen::Matrix<double, 6, 1> to_target;
  to_target.head<3>() = target_.position - reference_tcp_.position;
  to_target.tail<3>() = rotationError(target_.orientation, reference_tcp_.orientation);
  residual_ = to_target.head<3>().norm() + 0.1 * to_target.tail<3>().norm();

  const double lambda2 = config_.ik_damping * config_.ik_damping;
  const Eigen::Matrix<double, 6, 6> jjt = j * j.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(jjt);
  const Eigen::Matrix<double, kArmJoints, 6> pinv = j.transpose() * solver.solve(Eigen::Matrix<double, 6, 6>::Identity());
  Eigen::Matrix<double, kArmJoints, 1> dq = pinv * e;
  // posture in the null space, so the redundant elbow stays where the task does not care
  Eigen::Matrix<double, kArmJoints, 1> pull;
  for (int i = 0; i < kArmJoints; ++i) {
    pull[i] = config_.nullspace_gain * dt * (config_.posture[i] - q_ref_[i]);
    // near a limit the redundancy is spent on moving away from it, before the clamp would stall
    // the task
    const double to_lower = q_ref_[i] - lower_[i];
    const double to_upper = upper_[i] - q_ref_[i];
    if (to_lower < config_.limit_zone) {
      pull[i] += 4.0 * config_.nullspace_gain * dt * (config_.limit_zone - to_lower);
    }
    if (to_upper < config_.limit_zone) {
      pull[i] -= 4.0 * config_.nullspace_gain * dt * (config_.limit_zone - to_upper);
    }
  }
  const Eigen::Matrix<double, kArmJoints, kArmJoints> null =
      Eigen::Matrix<double, kArmJoints, kArmJoints>::Identity() - pinv * j;
  dq += null * pull;
  // joint speed limits scale the whole step, so the TCP keeps its straight path
  double scale = 1.0;
  for (int i = 0; i < kArmJoints; ++i) {
    const double limit = config_.max_joint_speed[i] * dt;
    if (std::abs(dq[i]) > limit) {
      scale = std::min(scale, limit / std::abs(dq[i]));
    }
  }
  for (int i = 0; i < kArmJoints; ++i) {
    // a reference that starts outside the working range (an arm put there, or pushed) is not
    // snapped back in one step, which would be a torque spike: it may only move inwards, and
    // the limit repulsion above brings it in at the joint speed limits
    const double lo = std::min(lower_[i] + config_.limit_margin, q_ref_[i]);
    const double hi = std::max(upper_[i] - config_.limit_margin, q_ref_[i]);
    const double next = std::clamp(q_ref_[i] + scale * dq[i], lo, hi);
    qd_ref_[i] = (next - q_ref_[i]) / dt;
    q_ref_[i] = next;
  }
}

std::string explainStatus(const CartesianController& arm, MotionStatus status) {
  std::string text = toString(status);
  if (status != MotionStatus::NotReachable) return text;
  const std::string limits = arm.jointsAtLimit();
  return limits.empty() ? text : text + " (" + limits + ")";
}

std::string CartesianController::jointsAtLimit(double within) const {
  std::string out;
  for (int i = 0; i < kArmJoints; ++i) {
    const bool at_lower = q_ref_[i] <= lower_[i] + config_.limit_margin + within;
    const bool at_upper = q_ref_[i] >= upper_[i] - config_.limit_margin - within;
    if (!at_lower && !at_upper) continue;
    char text[64];
    std::snprintf(text, sizeof text, "A%d at %.3f of %.3f rad", i + 1, q_ref_[i], at_lower ? lower_[i] : upper_[i]);
    if (!out.empty()) out += ", ";
    out += text;
  }
  return out;
}

void CartesianController::updateStatus(const World& world, double dt) {
  const Pose actual = tcpPose(world);
  const mjData* d = world.raw();
  // blocked: the arm stays away from its own reference, pushed by contact
  const double deviation = (actual.position - reference_tcp_.position).norm();
  blocked_for_ = deviation > config_.blocked_distance ? blocked_for_ + dt : 0.0;
  if (blocked_for_ > config_.blocked_time) {
    status_ = MotionStatus::Blocked;
    in_detour_ = false;
    return;
  }
  if (in_detour_) {
    status_ = MotionStatus::Moving;
    return;
  }
  if (!command_at_target_) {
    status_ = MotionStatus::Moving;
    return;
  }
  const double position_error = (actual.position - target_.position).norm();
  const double angle_error = actual.orientation.angularDistance(target_.orientation);
  double speed = 0.0;
  for (int i = 0; i < kArmJoints; ++i) {
    speed = std::max(speed, std::abs(d->qvel[layout_.dof[i]]));
  }
  if (position_error < config_.position_tolerance && angle_error < config_.orientation_tolerance &&
      speed < config_.settle_speed) {
    status_ = MotionStatus::Reached;
    return;
  }
  // at rest short of a reference that did reach the target: a contact holds the arm back by
  // less than blocked_distance (pressing an object into the table, a wrist on the table edge)
  const bool reference_there = residual_ < 0.2 * config_.position_tolerance;
  stuck_for_ = (reference_there && speed < config_.settle_speed) ? stuck_for_ + dt : 0.0;
  if (stuck_for_ > config_.stuck_time) {
    status_ = MotionStatus::Blocked;
    return;
  }
  // not reachable: at the target the IK residual stops shrinking while still large
  const double ik_tolerance = 0.2 * config_.position_tolerance;
  // progress means a real shrink, not the creep of a posture fighting a joint limit
  if (residual_ < 0.98 * best_residual_ - 1e-7) {
    best_residual_ = residual_;
    stalled_for_ = 0.0;
  } else {
    stalled_for_ += dt;
  }
  if (residual_ > ik_tolerance && stalled_for_ > config_.unreachable_time) {
    if (!detour_tried_ && detours_allowed_) {
      detour_tried_ = true;
      if (const auto q = searchConfiguration(world, target_)) {
        // the straight line is stuck, the target is not: go there in joint space
        startDetour(*q);
        return;
      }
    }
    status_ = MotionStatus::NotReachable;
    return;
  }
  status_ = MotionStatus::Moving;
}

void CartesianController::startDetour(const JointVector& q) {
  detour_from_ = q_ref_;
  detour_to_ = q;
  detour_elapsed_ = 0.0;
  detour_duration_ = 0.2;
  // a smoothstep's peak speed is 1.5 times its mean: the slowest joint at detour_speed of its
  // limit, and at least as long as the straight line between the end points would take (the
  // joint-space path itself can be longer), so the arm can follow
  for (int i = 0; i < kArmJoints; ++i) {
    const double joint_speed = config_.detour_speed * config_.max_joint_speed[i];
    detour_duration_ = std::max(detour_duration_, 1.5 * std::abs(detour_to_[i] - detour_from_[i]) / joint_speed);
  }
  const double tcp_distance = (kinematics(detour_to_, nullptr).position - reference_tcp_.position).norm();
  detour_duration_ = std::max(detour_duration_, 1.5 * tcp_distance / config_.max_linear_speed);
  in_detour_ = true;
  status_ = MotionStatus::Moving;
}

bool CartesianController::moveJointsTo(const World& world, const JointVector& q) {
  if (!initialised_) holdCurrent(world);
  if (!pathIsFree(world, q_ref_, q)) return false;
  target_ = kinematics(q, nullptr);
  beginMotion();
  // a joint-space move is no stalled straight line: the detour it would search for is this one
  detour_tried_ = true;
  startDetour(q);
  return true;
}

std::optional<JointVector> CartesianController::searchConfiguration(const World& world, const Pose& target) {
  // starts: where the reference is, the rest posture, then random configurations from a fixed
  // seed, so the same call always finds the same configuration
  std::vector<JointVector> starts{q_ref_, config_.posture};
  std::mt19937_64 rng(0x0c7a3d);
  for (int n = 0; n < config_.ik_restarts; ++n) {
    JointVector q{};
    for (int i = 0; i < kArmJoints; ++i) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      q[i] = lower_[i] + config_.limit_margin + u * (upper_[i] - lower_[i] - 2.0 * config_.limit_margin);
    }
    starts.push_back(q);
  }
  std::vector<std::pair<double, JointVector>> found;  // (distance from the reference, q)
  constexpr double lambda2 = 0.05 * 0.05;
  for (JointVector q : starts) {
    for (int iteration = 0; iteration < 300; ++iteration) {
      Eigen::Matrix<double, 6, kArmJoints> j;
      const Pose at = kinematics(q, &j);
      Eigen::Matrix<double, 6, 1> e;
      e.head<3>() = target.position - at.position;
      e.tail<3>() = rotationError(target.orientation, at.orientation);
      if (e.head<3>().norm() < 1e-4 && e.tail<3>().norm() < 1e-3) {
        double distance = 0.0;
        for (int i = 0; i < kArmJoints; ++i) distance += std::abs(q[i] - q_ref_[i]);
        found.emplace_back(distance, q);
        break;
      }
      const Eigen::Matrix<double, 6, 6> jjt = j * j.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
      Eigen::Matrix<double, kArmJoints, 1> dq = j.transpose() * jjt.ldlt().solve(e);
      const double norm = dq.norm();
      if (norm > 0.3) dq *= 0.3 / norm;  // small steps keep the search on one branch
      for (int i = 0; i < kArmJoints; ++i) {
        q[i] = std::clamp(q[i] + dq[i], lower_[i] + config_.limit_margin, upper_[i] - config_.limit_margin);
      }
    }
  }
  // the nearest configuration whose joint-space path from the reference is free
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [distance, q] : found) {
    if (pathIsFree(world, q_ref_, q)) return q;
  }
  return std::nullopt;
}

bool CartesianController::pathIsFree(const World& world, const JointVector& from, const JointVector& to) {
  // the scene as it is now, in the scratch data, with the arm moved along the straight line in
  // joint space; the robot may touch (a pre-grasp pose beside an object) but not press into
  // anything, itself included
  const mjModel* m = model_->raw();
  mjData* d = scratch_.get();
  std::copy(world.raw()->qpos, world.raw()->qpos + m->nq, d->qpos);
  // the fingers now stand as in the world here; the robot-only kinematics follows, so the IK's
  // Jacobians keep rounding as they would on this scratch
  if (arm_kinematics_) arm_kinematics_->takeOtherJoints(world.raw());
  double span = 0.0;
  for (int i = 0; i < kArmJoints; ++i) span = std::max(span, std::abs(to[i] - from[i]));
  const int samples = std::max(2, static_cast<int>(std::ceil(span / config_.detour_check_step)));
  for (int k = 1; k <= samples; ++k) {
    const double s = static_cast<double>(k) / samples;
    for (int i = 0; i < kArmJoints; ++i) d->qpos[layout_.qpos[i]] = from[i] + s * (to[i] - from[i]);
    callMuJoCo(model_->source(), "mj_collision", d, [c = check_model_.get(), d] {
      mj_kinematics(c, d);
      mj_collision(c, d);
    });
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& contact = d->contact[c];
      const bool robot = on_robot_[static_cast<std::size_t>(m->geom_bodyid[contact.geom1])] ||
                         on_robot_[static_cast<std::size_t>(m->geom_bodyid[contact.geom2])];
      if (robot && contact.dist < -config_.detour_clearance) return false;
    }
  }
  return true;
}

void CartesianController::advanceDetour(double dt) {
  detour_elapsed_ += dt;
  const double u = std::min(1.0, detour_elapsed_ / detour_duration_);
  const double s = u * u * (3.0 - 2.0 * u);  // smoothstep: starts and stops at rest
  const double ds = 6.0 * u * (1.0 - u) / detour_duration_;
  for (int i = 0; i < kArmJoints; ++i) {
    const double span = detour_to_[i] - detour_from_[i];
    q_ref_[i] = detour_from_[i] + s * span;
    qd_ref_[i] = ds * span;
  }
  reference_tcp_ = kinematics(q_ref_, nullptr);
  if (u >= 1.0) {
    // there: back to Cartesian control, holding the target
    in_detour_ = false;
    commanded_ = target_;
    command_at_target_ = true;
    speed_ = 0.0;
    stalled_for_ = 0.0;
    stuck_for_ = 0.0;
    best_residual_ = 1e9;
  }
}

double CartesianController::rehearse(const std::vector<Pose>& world_targets, const std::vector<bool>& stops,
                                     double dt, double settle, double give_up_at) {
  return rehearseImpl(world_targets, stops, dt, settle, give_up_at, nullptr, nullptr);
}

RehearsalResult CartesianController::rehearse(const std::vector<Pose>& world_targets, const std::vector<bool>& stops,
                                              double dt, double settle, const RehearsalScene& scene, double give_up_at) {
  RehearsalResult out;
  out.residual = rehearseImpl(world_targets, stops, dt, settle, give_up_at, &scene, &out.strike);
  return out;
}

double CartesianController::rehearseImpl(const std::vector<Pose>& world_targets, const std::vector<bool>& stops,
                                         double dt, double settle, double give_up_at, const RehearsalScene* scene,
                                         std::optional<RehearsalStrike>* strike) {
  // everything advanceCommand and solveIkStep change, restored on the way out
  const JointVector q_ref = q_ref_, qd_ref = qd_ref_;
  const Pose target = target_, commanded = commanded_, reference = reference_tcp_;
  const double speed = speed_, residual = residual_;
  const bool at_target = command_at_target_;

  // The scene check works on the scratch data: the scene's positions once, then per check the
  // arm's joints (and the carried body's free joint). The IK does not read the scratch when the
  // robot-only kinematics serves it, and rewrites only the arm's joints when it does.
  const mjModel* m = model_->raw();
  mjData* d = scratch_.get();
  std::vector<char> obstacle;
  std::vector<std::pair<int, int>> touching;  // (mover, obstacle) pairs that overlap already
  int carried_qpos = -1;
  bool carrying = false;
  Pose tcp_T_carried;
  if (scene) {
    std::copy(scene->world->raw()->qpos, scene->world->raw()->qpos + m->nq, d->qpos);
    obstacle.assign(static_cast<std::size_t>(m->nbody), 0);
    for (const int b : scene->obstacles)
      if (b > 0 && b < m->nbody) obstacle[static_cast<std::size_t>(b)] = 1;
    if (scene->grasped > 0 && scene->grasped < m->nbody) {
      obstacle[static_cast<std::size_t>(scene->grasped)] = 1;
      const int j = m->body_jntadr[scene->grasped];
      if (m->body_jntnum[scene->grasped] == 1 && m->jnt_type[j] == mjJNT_FREE) carried_qpos = m->jnt_qposadr[j];
    }
  }
  const auto carry = [&] {
    carrying = carried_qpos >= 0;
    if (!carrying) return;
    tcp_T_carried = reference_tcp_.inverse() * scene->world->bodyPose(scene->grasped);
    // what it stands on now is lifted off, not struck: a lift that first presses a cup a few
    // millimetres onto its part (the rehearsed close is not the physical one to the millimetre)
    // pushes nothing over
    for (const int b : scene->world->bodiesTouching(scene->grasped)) touching.emplace_back(scene->grasped, b);
  };
  // the overlaps of the arm (and the carried body) at the reference now, or the first
  // that is new, as (mover, obstacle, depth)
  const auto overlaps = [&](const auto& report) {
    for (int i = 0; i < kArmJoints; ++i) d->qpos[layout_.qpos[i]] = q_ref_[i];
    if (carrying) {
      const Pose p = reference_tcp_ * tcp_T_carried;
      double* q = d->qpos + carried_qpos;
      q[0] = p.position.x(), q[1] = p.position.y(), q[2] = p.position.z();
      q[3] = p.orientation.w(), q[4] = p.orientation.x(), q[5] = p.orientation.y(), q[6] = p.orientation.z();
    }
    callMuJoCo(model_->source(), "mj_collision", d, [c = check_model_.get(), d] {
      mj_kinematics(c, d);
      mj_collision(c, d);
    });
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& contact = d->contact[c];
      if (contact.dist >= -scene->clearance) continue;
      int a = m->geom_bodyid[contact.geom1], b = m->geom_bodyid[contact.geom2];
      const auto mover = [&](int body) {
        return on_robot_[static_cast<std::size_t>(body)] || (carrying && scene->carried_strikes && body == scene->grasped);
      };
      const auto blocks = [&](int body) {
        return obstacle[static_cast<std::size_t>(body)] && !(carrying && body == scene->grasped);
      };
      if (!(mover(a) && blocks(b))) std::swap(a, b);
      if (!(mover(a) && blocks(b))) continue;
      if (report(a, b, -contact.dist)) return;
    }
  };
  const auto note_touching = [&] {
    overlaps([&](int a, int b, double) {
      touching.emplace_back(a, b);
      return false;
    });
  };
  const auto struck = [&](std::size_t at) {
    overlaps([&](int a, int b, double depth) {
      if (std::find(touching.begin(), touching.end(), std::make_pair(a, b)) != touching.end()) return false;
      *strike = RehearsalStrike{b, a, depth, at};
      return true;
    });
    return strike->has_value();
  };
  if (scene) {
    if (scene->carried) carry();
    note_touching();
  }

  double worst = 0.0;
  for (std::size_t i = 0; i < world_targets.size(); ++i) {
    // as setTarget does for the reference: the command restarts from it towards the new pose
    target_ = world_targets[i];
    target_.orientation.normalize();
    commanded_ = reference_tcp_;
    command_at_target_ = false;
    advanceCommand(dt);
    solveIkStep(dt);
    const bool stop = (i < stops.size() && stops[i]) || i + 1 == world_targets.size();
    // after the first strike the rehearsal goes on unchecked: its residual is the plain one
    const bool checking = scene && !strike->has_value();
    if (checking && !stop && i % static_cast<std::size_t>(std::max(1, scene->check_every)) == 0) (void)struck(i);
    if (stop) {
      // the reference goes on to the stop while it settles (it lags the targets by up to the
      // acceleration's ramp): checked on that way too
      int k = 0;
      for (double t = 0.0; t < settle; t += dt, ++k) {
        advanceCommand(dt);
        solveIkStep(dt);
        if (scene && !strike->has_value() && k % std::max(1, scene->check_every) == 0) (void)struck(i);
      }
      worst = std::max(worst, residual_);
      if (worst >= give_up_at) break;
      if (scene && !strike->has_value()) (void)struck(i);
      if (scene && i == scene->grasped_at && !carrying) {
        // the fingers close here: from now on the body goes with the hand, resting where it is
        carry();
        note_touching();
      }
    }
  }
  q_ref_ = q_ref;
  qd_ref_ = qd_ref;
  target_ = target;
  commanded_ = commanded;
  reference_tcp_ = reference;
  speed_ = speed;
  residual_ = residual;
  command_at_target_ = at_target;
  return worst;
}

void CartesianController::update(World& world) {
  const profiling::Scope scope("controller");
  if (!initialised_) {
    // a target given before the first step survives: only the reference starts at the arm
    const bool has_target = status_ == MotionStatus::Moving;
    const Pose wanted = target_;
    holdCurrent(world);
    if (has_target) {
      setTarget(wanted);
    }
  }
  if (rebase_) {
    const Pose wanted = target_;
    holdCurrent(world);
    setTarget(wanted);
    rebase_ = false;
  }
  const double dt = world.model().timestep();
  if (in_detour_) {
    advanceDetour(dt);
  } else if (status_ != MotionStatus::Blocked) {
    advanceCommand(dt);
    solveIkStep(dt);
  } else {
    qd_ref_.fill(0.0);
  }
  updateStatus(world, dt);

  mjData* d = world.rawMutable();
  const mjModel* m = world.rawModel();
  for (int i = 0; i < kArmJoints; ++i) {
    const int dof = layout_.dof[i];
    // impedance around the reference; bias forces (gravity, Coriolis) of the arm and gripper are
    // cancelled, and the joint's own damping is fed forward along the reference speed
    const double tau = config_.stiffness[i] * (q_ref_[i] - d->qpos[layout_.qpos[i]]) +
                       config_.damping[i] * (qd_ref_[i] - d->qvel[dof]) + d->qfrc_bias[dof] +
                       m->dof_damping[dof] * qd_ref_[i];
    d->ctrl[layout_.actuator[i]] = tau;
  }
}

}  // namespace octamp::sim
