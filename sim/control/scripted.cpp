#include "sim/control/scripted.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace octamp::sim {

namespace {

ScriptResult fail(const std::string& phase, const std::string& why) { return {false, phase + ": " + why}; }

ScriptResult move(World& world, Robot& robot, const Pose& target, const std::string& phase,
                  const ScriptConfig& config) {
  const MotionResult r = robot.moveTo(world, target, config.timeout);
  if (r.status != MotionStatus::Reached) {
    return fail(phase, r.status == MotionStatus::Moving ? std::string("timed out") : explainStatus(robot.arm(), r.status));
  }
  return {};
}

// moves the hand over to `above` at the higher of its current and its goal height, then down:
// a straight diagonal line would sweep the held object or the wrist through what stands between
ScriptResult carry(World& world, Robot& robot, const Eigen::Vector3d& above, const Eigen::Quaterniond& orientation,
                   const ScriptConfig& config) {
  const Eigen::Vector3d now = robot.arm().tcpPose(world).position;
  const double height = std::max(now.z(), above.z());
  if (auto r = move(world, robot, {Eigen::Vector3d(above.x(), above.y(), height), orientation}, "transfer", config); !r.ok) {
    return r;
  }
  return move(world, robot, {above, orientation}, "transfer", config);
}

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

// wraps an angle into (-pi, pi]
double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

Eigen::Quaterniond topDownOrientation(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
}

Eigen::Quaterniond sideOrientation(double approach_yaw) {
  // tool z along the approach, tool x up, so tool y (the pinch) is horizontal
  const Eigen::Vector3d z(std::cos(approach_yaw), std::sin(approach_yaw), 0.0);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  return Eigen::Quaterniond(r);
}

double nearestSymmetricYaw(const Pose& object, double hint, double symmetry) {
  const double base = yawOf(object.orientation);
  const double k = std::round(wrap(hint - base) / symmetry);
  return wrap(base + k * symmetry);
}

ScriptResult pickFromTop(World& world, Robot& robot, std::string_view object, const ScriptConfig& config) {
  const int body = world.model().bodyId(object);
  const Pose pose = world.bodyPose(body);
  // a box looks the same every quarter turn: keep the wrist near its current yaw
  const double tool_yaw = yawOf(robot.arm().tcpPose(world).orientation * Eigen::Quaterniond(
                                    Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX())));
  const double yaw = nearestSymmetricYaw(pose, tool_yaw, std::numbers::pi / 2.0);
  const Eigen::Quaterniond down = topDownOrientation(yaw);
  robot.release(world);
  const Eigen::Vector3d above = pose.position + Eigen::Vector3d(0.0, 0.0, config.approach_height);
  if (auto r = move(world, robot, {above, down}, "approach", config); !r.ok) return r;
  if (auto r = move(world, robot, {pose.position, down}, "descend", config); !r.ok) return r;
  if (robot.grasp(world) != body) {
    return fail("grasp", "fingers did not close on " + std::string(object));
  }
  const Eigen::Vector3d lifted = pose.position + Eigen::Vector3d(0.0, 0.0, config.lift_height);
  if (auto r = move(world, robot, {lifted, down}, "lift", config); !r.ok) return r;
  if (robot.gripper().graspedBody(world) != body) {
    return fail("lift", std::string(object) + " slipped out of the grasp");
  }
  return {};
}

ScriptResult placeFromTop(World& world, Robot& robot, const Eigen::Vector3d& centre, const ScriptConfig& config) {
  const int body = robot.gripper().graspedBody(world);
  if (body < 0) {
    return fail("place", "nothing is held");
  }
  // the object hangs in the hand; carry the hand so the object's centre lands on `centre`
  const Pose tcp = robot.arm().tcpPose(world);
  const Eigen::Vector3d hand_offset = tcp.position - world.bodyPose(body).position;
  const Eigen::Quaterniond orientation = tcp.orientation;
  const Eigen::Vector3d up(0.0, 0.0, config.lift_height);
  if (auto r = carry(world, robot, centre + hand_offset + up, orientation, config); !r.ok) return r;
  // stop a hair above the support so the hand does not press the object into it
  const Eigen::Vector3d down(0.0, 0.0, 0.002);
  if (auto r = move(world, robot, {centre + hand_offset + down, orientation}, "lower", config); !r.ok) return r;
  robot.release(world, config.release_width);
  const Eigen::Vector3d retreat(0.0, 0.0, config.approach_height);
  const Pose back{robot.arm().tcpPose(world).position + retreat, orientation};
  if (auto r = move(world, robot, back, "retreat", config); !r.ok) return r;
  return {};
}

ScriptResult pickFromSide(World& world, Robot& robot, std::string_view object, double approach_yaw,
                          double height, const ScriptConfig& config) {
  const int body = world.model().bodyId(object);
  const Pose pose = world.bodyPose(body);
  // the 12-sided containers offer flat faces every 30 degrees
  const double yaw = nearestSymmetricYaw(pose, approach_yaw, std::numbers::pi / 6.0);
  const Eigen::Quaterniond side = sideOrientation(yaw);
  const Eigen::Vector3d dir(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d grasp = pose.position + pose.orientation * Eigen::Vector3d(0.0, 0.0, height);
  robot.release(world);
  const Eigen::Vector3d pre = grasp - config.side_retreat * dir;
  // turn the hand sideways high above everything on the way, then come down beside the object
  const double clear = world.worldBoundingBox(body).max().z() + config.approach_height;
  if (auto r = move(world, robot, {Eigen::Vector3d(pre.x(), pre.y(), clear), side}, "approach", config); !r.ok) return r;
  if (auto r = move(world, robot, {pre, side}, "align", config); !r.ok) return r;
  if (auto r = move(world, robot, {grasp, side}, "enter", config); !r.ok) return r;
  if (robot.grasp(world) != body) {
    return fail("grasp", "fingers did not close on " + std::string(object));
  }
  const Eigen::Vector3d lifted = grasp + Eigen::Vector3d(0.0, 0.0, config.lift_height);
  if (auto r = move(world, robot, {lifted, side}, "lift", config); !r.ok) return r;
  if (robot.gripper().graspedBody(world) != body) {
    return fail("lift", std::string(object) + " slipped out of the grasp");
  }
  return {};
}

ScriptResult placeFromSide(World& world, Robot& robot, const Eigen::Vector3d& base,
                           const ScriptConfig& config) {
  const int body = robot.gripper().graspedBody(world);
  if (body < 0) {
    return fail("place", "nothing is held");
  }
  const Pose tcp = robot.arm().tcpPose(world);
  const Eigen::Vector3d hand_offset = tcp.position - world.bodyPose(body).position;
  const Eigen::Vector3d up(0.0, 0.0, config.lift_height);
  if (auto r = carry(world, robot, base + hand_offset + up, tcp.orientation, config); !r.ok) return r;
  const Eigen::Vector3d down(0.0, 0.0, 0.002);
  if (auto r = move(world, robot, {base + hand_offset + down, tcp.orientation}, "lower", config); !r.ok) return r;
  robot.release(world);
  const Eigen::Vector3d dir = tcp.orientation * Eigen::Vector3d::UnitZ();
  const Pose back{robot.arm().tcpPose(world).position - config.side_retreat * dir, tcp.orientation};
  if (auto r = move(world, robot, back, "retreat", config); !r.ok) return r;
  const Pose above{back.position + Eigen::Vector3d(0, 0, 0.08), tcp.orientation};
  if (auto r = move(world, robot, above, "clear", config); !r.ok) return r;
  return {};
}

ScriptResult pourInto(World& world, Robot& robot, std::string_view cup, const PourConfig& pour,
                      const ScriptConfig& config) {
  const int bottle = robot.gripper().graspedBody(world);
  if (bottle < 0) {
    return fail("pour", "nothing is held");
  }
  const Pose tcp = robot.arm().tcpPose(world);
  const Eigen::Isometry3d tcp_T_world = toIsometry(tcp).inverse();
  // the mouth as the hand holds it: wherever the grasp happened to land on the bottle
  const Eigen::Vector3d mouth_world = toIsometry(world.bodyPose(bottle)) * Eigen::Vector3d(0, 0, pour.bottle_height);
  const Eigen::Vector3d mouth_in_tcp = tcp_T_world * mouth_world;
  const Eigen::Vector3d approach = tcp.orientation * Eigen::Vector3d::UnitZ();
  const Pose cup_pose = world.bodyPose(cup);
  const Eigen::Vector3d rim = cup_pose.position + cup_pose.orientation * Eigen::Vector3d(0, 0, world.localBoundingBox(cup).max().z());
  // the pour goes towards the cup along the approach
  const double towards = approach.dot(rim - world.bodyPose(bottle).position) >= 0.0 ? 1.0 : -1.0;
  Eigen::Vector3d ahead = towards * approach;
  ahead.z() = 0.0;
  ahead.normalize();
  // the tilt about the tool's y (the pinch axis) that swings the mouth ahead: which way that is
  // depends on which way up the fingers hold the bottle, so of the two tilts the one that
  // brings the mouth further ahead is taken. A tilt assumed from the tool's x pointing up
  // swings back the mouth of a bottle held the other way up, and sends the hand beyond the
  // cup, bringing the upright bottle down onto it
  const auto tiltedBy = [&](double angle) {
    return Eigen::Quaterniond(tcp.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY())));
  };
  const Eigen::Quaterniond one_way = tiltedBy(-pour.tilt), other_way = tiltedBy(pour.tilt);
  const Eigen::Quaterniond tilted =
      (one_way * mouth_in_tcp).dot(ahead) >= (other_way * mouth_in_tcp).dot(ahead) ? one_way : other_way;
  const Eigen::Vector3d mouth_goal = rim + Eigen::Vector3d(0, 0, pour.mouth_clearance) - pour.lead * ahead;
  const Eigen::Vector3d hand = mouth_goal - tilted * mouth_in_tcp;
  if (auto r = move(world, robot, {hand, tcp.orientation}, "pour transfer", config); !r.ok) return r;
  ScriptResult result;
  {
    const ScopedSpeedLimits slow_turn(robot.arm(), robot.arm().config().max_linear_speed, pour.angular_speed);
    result = move(world, robot, {hand, tilted}, "tilt", config);
    if (result.ok) {
      robot.wait(world, pour.pour_time);
      result = move(world, robot, {hand, tcp.orientation}, "upright", config);
    }
  }
  if (result.ok && robot.gripper().graspedBody(world) != bottle) {
    return fail("pour", "the bottle slipped out of the grasp");
  }
  return result;
}

}  // namespace octamp::sim
