#include "sim/execution/perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace octamp::sim {

namespace {

// A displacement's force: a stiff, critically damped spring to the path (50 rad/s, so the
// friction of a cup or a bottle leaves the object a few millimetres behind), held for a moment
// at the end so the object stops there, never more than a firm hand's push.
constexpr double kTrackStiffness = 2500.0;  // 1/s^2, times the mass
constexpr double kTrackDamping = 100.0;     // 1/s, times the mass
constexpr double kHoldAtTheEnd = 0.15;      // s
constexpr double kMaxTrackForce = 20.0;     // N
constexpr double kMaxTrackTorque = 1.0;     // N m
// how far above the object's lowest point the force acts: at the table, friction's moment
// about the centre of mass would tip a slender object pushed at its centre
constexpr double kPushAboveTheBottom = 0.01;
// A knock's spring, softer than a slide's: the top of a standing object answers a push with a
// third of the object's mass or less (it turns about its bottom edge), and the slide's gains on
// that leave the explicit force unstable within a 5 ms step.
constexpr double kKnockStiffness = 400.0;  // 1/s^2, times the mass
constexpr double kKnockDamping = 40.0;     // 1/s, times the mass
// m from the table's top within which an object's lowest point stands on it (a cup nested in
// another sits on the outer one's bottom, higher)
constexpr double kOnTheTable = 0.003;
// how far below its top a knock acts: a finger's pad against a rim
constexpr double kPushBelowTheTop = 0.01;
// s after a push's force ends at which how far it moved the object is measured: it slides on
constexpr double kMeasureAfterPush = 0.5;

bool isSlide(const Perturbation& p) { return p.move && !p.at_the_top; }
// s the force of a disturbance acts: a slide holds the object at its end a moment
double forceSeconds(const Perturbation& p) { return p.duration + (isSlide(p) ? kHoldAtTheEnd : 0.0); }
// s from its start at which a disturbance's displacement is measured: a slide as its hold ends
// (later, the robot may already be carrying the object), a push or a knock once the object slid
// on or fell
double measuredAfter(const Perturbation& p) { return forceSeconds(p) + (isSlide(p) ? 0.0 : kMeasureAfterPush); }

double yawOf(const Pose& pose) {
  const Eigen::Vector3d x = pose.orientation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

// minimum-jerk progress along [0, 1] and its rate, at s = elapsed / duration
std::pair<double, double> minimumJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  const double s2 = s * s;
  return {s2 * s * (10.0 - 15.0 * s + 6.0 * s2), 30.0 * s2 * (1.0 - 2.0 * s + s2)};
}

// The horizontal force of a spring and damper (gains times the mass) that leads a point `at`,
// moving at `velocity`, along the minimum-jerk path from `from` by `move` over `duration`,
// never more than a firm hand's push.
Eigen::Vector3d leadingForce(double mass, double stiffness, double damping, const Eigen::Vector2d& from, const Displacement& move,
                             double duration, double elapsed, const Eigen::Vector3d& at, const Eigen::Vector3d& velocity) {
  const auto [progress, rate] = minimumJerk(elapsed / duration);
  const Eigen::Vector2d goal = from + progress * move.shift;
  const Eigen::Vector2d goal_velocity = (rate / duration) * move.shift;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  force.head<2>() = mass * (stiffness * (goal - at.head<2>()) + damping * (goal_velocity - velocity.head<2>()));
  if (force.norm() > kMaxTrackForce) force *= kMaxTrackForce / force.norm();
  return force;
}

// velocity of a point fixed in body `b` (World::bodyVelocity is the centre of mass's)
Eigen::Vector3d pointVelocity(const World& world, int b, const Eigen::Vector3d& point) {
  const mjData* d = world.raw();
  const Twist twist = world.bodyVelocity(b);
  return twist.linear + twist.angular.cross(point - Eigen::Vector3d(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]));
}

// `force` acting at `point` and a free `torque`, as xfrc_applied takes them: at the centre of
// mass, plus the force's moment about it
void applyAt(World& world, int b, const Eigen::Vector3d& point, const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  mjData* d = world.rawMutable();
  const Eigen::Vector3d com(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]);
  const Eigen::Vector3d moment = (point - com).cross(force) + torque;
  double* xfrc = d->xfrc_applied + 6 * b;
  for (int k = 0; k < 3; ++k) {
    xfrc[k] = force[k];
    xfrc[3 + k] = moment[k];
  }
}

double number(const std::string& s, const std::string& what, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v))
    throw std::invalid_argument("perturbation '" + text + "': " + what + " '" + s + "' is not a number");
  return v;
}

std::vector<std::string> split(const std::string& s, char by) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, by);) out.push_back(part);
  return out;
}

}  // namespace

Perturbation parse_perturbation(const std::string& text) {
  Perturbation p;
  p.text = text;
  const auto at = text.find('@');
  if (at == std::string::npos)
    throw std::invalid_argument("perturbation '" + text + "': missing '@TRIGGER' (t=S, near=D or action=N)");
  const std::string head = text.substr(0, at);
  std::string trigger = text.substr(at + 1);
  if (trigger.rfind("replay,", 0) == 0) {
    p.during_replay_only = true;
    trigger = trigger.substr(7);
  }
  const std::vector<std::string> parts = split(head, ':');
  if (parts.size() < 2 || parts.size() > 3 || parts[0].empty())
    throw std::invalid_argument("perturbation '" + text +
                                "': expected OBJECT:FX,FY,FZ[:DURATION]@TRIGGER, OBJECT:move=DX,DY[,DYAW][:DURATION]@TRIGGER "
                                "or OBJECT:knock=DX,DY[:DURATION]@TRIGGER");
  p.object = parts[0];
  if (parts[1].rfind("move=", 0) == 0) {
    const std::vector<std::string> m = split(parts[1].substr(5), ',');
    if (m.size() != 2 && m.size() != 3)
      throw std::invalid_argument("perturbation '" + text + "': a displacement is move=DX,DY or move=DX,DY,DYAW");
    Displacement d;
    d.shift = {number(m[0], "displacement", text), number(m[1], "displacement", text)};
    if (m.size() == 3) d.yaw = number(m[2], "turn (degrees)", text) * std::numbers::pi / 180.0;
    // a hand slides an object across a table part, not across the room
    if (d.shift.norm() > 0.5 || std::abs(d.yaw) > std::numbers::pi)
      throw std::invalid_argument("perturbation '" + text + "': a displacement is at most 0.5 m and 180 degrees");
    p.move = d;
    p.duration = 0.5;
  } else if (parts[1].rfind("knock=", 0) == 0) {
    const std::vector<std::string> k = split(parts[1].substr(6), ',');
    if (k.size() != 2) throw std::invalid_argument("perturbation '" + text + "': a knock is knock=DX,DY (metres, the top's way)");
    Displacement d;
    d.shift = {number(k[0], "knock", text), number(k[1], "knock", text)};
    if (d.shift.norm() > 0.3) throw std::invalid_argument("perturbation '" + text + "': a knock leads the top at most 0.3 m");
    p.move = d;
    p.at_the_top = true;
    p.duration = 0.3;
  } else {
    const std::vector<std::string> f = split(parts[1], ',');
    if (f.size() != 3) throw std::invalid_argument("perturbation '" + text + "': the force needs three components FX,FY,FZ");
    for (int i = 0; i < 3; ++i) p.force[i] = number(f[static_cast<std::size_t>(i)], "force component", text);
  }
  if (parts.size() == 3) p.duration = number(parts[2], "duration", text);
  if (!(p.duration > 0.0) || p.duration > 5.0)
    throw std::invalid_argument("perturbation '" + text + "': the duration must be in (0, 5] s");
  if (trigger.rfind("t=", 0) == 0) {
    p.at_time = number(trigger.substr(2), "time", text);
    if (*p.at_time < 0.0) throw std::invalid_argument("perturbation '" + text + "': the time must be >= 0");
  } else if (trigger.rfind("near=", 0) == 0) {
    p.near = number(trigger.substr(5), "distance", text);
    if (!(*p.near > 0.0)) throw std::invalid_argument("perturbation '" + text + "': the distance must be > 0");
  } else if (trigger.rfind("action=", 0) == 0) {
    const double n = number(trigger.substr(7), "action number", text);
    if (n < 1.0 || n != std::floor(n) || n > 1000.0)
      throw std::invalid_argument("perturbation '" + text + "': the action number must be a whole number from 1");
    p.at_action = static_cast<int>(n);
  } else {
    throw std::invalid_argument("perturbation '" + text + "': unknown trigger '" + trigger + "' (t=S, near=D or action=N)");
  }
  return p;
}

PerturbationSchedule::PerturbationSchedule(std::vector<Perturbation> pushes, std::vector<int> bodies, double start_time,
                                           std::optional<double> table_top)
    : pushes_(std::move(pushes)), bodies_(std::move(bodies)), started_(pushes_.size(), -1.0),
      done_(pushes_.size(), false), start_position_(pushes_.size()), start_yaw_(pushes_.size(), 0.0),
      push_height_(pushes_.size(), 0.0), knocked_point_(pushes_.size(), Eigen::Vector3d::Zero()), moved_(pushes_.size(), -1.0), start_time_(start_time),
      table_top_(table_top) {}

double PerturbationSchedule::secondsToMeasure(double now) const noexcept {
  double wait = 0.0;
  for (std::size_t i = 0; i < pushes_.size(); ++i) {
    if (started_[i] < 0.0 || moved_[i] >= 0.0) continue;
    const double measured_at = started_[i] + measuredAfter(pushes_[i]);
    wait = std::max(wait, measured_at - now);
  }
  return wait;
}

// A knock's force: the spring leads the knocked point and acts there (at the centre of mass,
// plus its moment), so the object tips about its bottom edge or slides as friction and its
// weight decide.
void PerturbationSchedule::knock(World& world, std::size_t i, double elapsed) {
  const Perturbation& p = pushes_[i];
  const int b = bodies_[i];
  const Eigen::Vector3d point = world.bodyPose(b).transform(knocked_point_[i]);
  const Eigen::Vector3d force = leadingForce(world.rawModel()->body_mass[b], kKnockStiffness, kKnockDamping,
                                             start_position_[i].head<2>(), *p.move, p.duration, elapsed, point,
                                             pointVelocity(world, b, point));
  applyAt(world, b, point, force, Eigen::Vector3d::Zero());
}

void PerturbationSchedule::update(World& world, const Eigen::Vector3d& tcp, bool replaying,
                                  const std::function<int()>& held_body) {
  mjData* d = world.rawMutable();
  const mjModel* m = world.rawModel();
  for (std::size_t i = 0; i < pushes_.size(); ++i) {
    const Perturbation& p = pushes_[i];
    const int b = bodies_[i];
    if (done_[i]) {
      if (moved_[i] < 0.0 && world.time() - started_[i] >= measuredAfter(p)) {
        const Pose now = world.bodyPose(b);
        moved_[i] = (now.position - start_position_[i]).head<2>().norm();
        char text[200];
        if (isSlide(p)) {
          std::snprintf(text, sizeof text, "t=%.3f s: %s moved %.1f mm (asked %.1f mm), turned %.1f deg (asked %.1f deg)",
                        world.time(), p.object.c_str(), moved_[i] * 1000.0, p.move->shift.norm() * 1000.0,
                        std::remainder(yawOf(now) - start_yaw_[i], 2.0 * std::numbers::pi) * 180.0 / std::numbers::pi,
                        p.move->yaw * 180.0 / std::numbers::pi);
        } else {
          const double up = std::clamp((now.orientation * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0);
          std::snprintf(text, sizeof text, "t=%.3f s: %s moved %.1f mm, tilted %.0f deg", world.time(), p.object.c_str(),
                        moved_[i] * 1000.0, std::acos(up) * 180.0 / std::numbers::pi);
        }
        fired_.emplace_back(text);
      }
      continue;
    }
    double* xfrc = d->xfrc_applied + 6 * b;
    if (started_[i] < 0.0) {
      const Eigen::Vector3d at = world.bodyPose(b).position;
      const bool fire = (p.at_time && world.time() - start_time_ >= *p.at_time) ||
                        (p.near && (tcp - at).norm() <= *p.near) || (p.at_action && actions_started_ >= *p.at_action);
      if (!fire || (p.during_replay_only && !replaying)) continue;
      // a slide or a knock is done to an object that stands on the table, not to one in the
      // hand or resting on another
      if (p.move && ((table_top_ && std::abs(world.worldBoundingBox(b).min().z() - *table_top_) >= kOnTheTable) ||
                     b == held_body()))
        continue;
      started_[i] = world.time();
      start_position_[i] = at;
      start_yaw_[i] = yawOf(world.bodyPose(b));
      push_height_[i] = world.worldBoundingBox(b).min().z() + kPushAboveTheBottom;
      knocked_point_[i] = world.bodyPose(b).inverse().transform(
          Eigen::Vector3d(at.x(), at.y(), world.worldBoundingBox(b).max().z() - kPushBelowTheTop));
      char text[200];
      if (p.at_the_top) {
        std::snprintf(text, sizeof text, "t=%.3f s: knocking %s's top by (%g, %g) m over %g s", world.time(), p.object.c_str(),
                      p.move->shift.x(), p.move->shift.y(), p.duration);
      } else if (p.move) {
        std::snprintf(text, sizeof text, "t=%.3f s: sliding %s by (%g, %g) m, %g deg over %g s", world.time(),
                      p.object.c_str(), p.move->shift.x(), p.move->shift.y(), p.move->yaw * 180.0 / std::numbers::pi,
                      p.duration);
      } else {
        for (int k = 0; k < 3; ++k) xfrc[k] = p.force[k];
        std::snprintf(text, sizeof text, "t=%.3f s: pushed %s by (%g, %g, %g) N for %g s", world.time(), p.object.c_str(),
                      p.force.x(), p.force.y(), p.force.z(), p.duration);
      }
      fired_.emplace_back(text);
    }
    const double elapsed = world.time() - started_[i];
    if (elapsed >= forceSeconds(p)) {
      for (int k = 0; k < 6; ++k) xfrc[k] = 0.0;
      done_[i] = true;
      continue;
    }
    if (!p.move) continue;
    if (p.at_the_top) {
      knock(world, i, elapsed);
      continue;
    }
    // the object's origin led along the path, the force acting low on it; damped on the centre
    // of mass's velocity, as a tip's rocking would feed the origin's back into the force
    const Pose pose = world.bodyPose(b);
    const Eigen::Vector3d force = leadingForce(m->body_mass[b], kTrackStiffness, kTrackDamping, start_position_[i].head<2>(),
                                               *p.move, p.duration, elapsed, pose.position, world.bodyVelocity(b).linear);
    // its turn: the principal moment about the body's own z axis (the objects stand on or hang from it)
    const auto [progress, rate] = minimumJerk(elapsed / p.duration);
    const double goal_yaw = start_yaw_[i] + progress * p.move->yaw;
    const double goal_spin = (rate / p.duration) * p.move->yaw;
    const double spin_torque =
        std::clamp(m->body_inertia[3 * b + 2] * (kTrackStiffness * std::remainder(goal_yaw - yawOf(pose), 2.0 * std::numbers::pi) +
                                                 kTrackDamping * (goal_spin - world.bodyVelocity(b).angular.z())),
                   -kMaxTrackTorque, kMaxTrackTorque);
    const Eigen::Vector3d com(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]);
    applyAt(world, b, Eigen::Vector3d(com.x(), com.y(), push_height_[i]), force, Eigen::Vector3d(0, 0, spin_torque));
  }
}

}  // namespace octamp::sim
