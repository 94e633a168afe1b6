#include "sim/control/trials.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "sim/control/scripted.hpp"
#include "sim/world/error.hpp"
#include "sim/world/water.hpp"

namespace octamp::sim {

namespace {

constexpr double kTableTop = 0.70;

const Eigen::Vector3d& partCentre(const std::string& part) {
  static const Eigen::Vector3d l(0.55, 0.18, kTableTop), m(0.55, 0.0, kTableTop), r(0.55, -0.18, kTableTop);
  if (part == "tablel") return l;
  if (part == "tablem") return m;
  if (part == "tabler") return r;
  throw NameError("trials: no table part '" + part + "'");
}

// MuJoCo 2.2's box-box collision returns bogus contacts up to 19 cm deep for about one yaw in
// ten when two boxes touch at exactly zero distance (measured; 0.1 mm either way is fine), so
// objects are put down a tenth of a millimetre above their support and drop onto it
constexpr double kDropGap = 1e-4;

Pose upright(const Eigen::Vector3d& p, double yaw) {
  return {p + Eigen::Vector3d(0.0, 0.0, kDropGap), Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
}

double tilt(const Pose& p) {
  return std::acos(std::clamp((p.orientation * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
}

std::string otherPart(const std::string& a, const std::string& b) {
  for (const char* p : {"tablel", "tablem", "tabler"}) {
    if (a != p && b != p) return p;
  }
  return "tablem";
}

// where the side approach comes from: the outer side of an outer part, or away from the goal
double approachYaw(const std::string& from, const std::string& to) {
  const double from_y = partCentre(from).y();
  const double away = from_y != 0.0 ? from_y : -partCentre(to).y();
  // approach yaw is the direction of travel; coming in diagonally from the robot's side (60
  // degrees off its forward axis) keeps the wrist far from its limits
  return away > 0.0 ? -std::numbers::pi / 3.0 : std::numbers::pi / 3.0;
}

}  // namespace

std::string TrialSpec::label() const {
  switch (kind) {
    case Kind::BoxToPart: return object + " " + from_part + "->" + to_part;
    case Kind::BoxOnBox: return object + " " + from_part + "->on " + onto;
    case Kind::ContainerBySide: return object + " by side " + from_part + "->" + to_part;
    case Kind::Pour: return object + " on " + from_part + " pours into " + onto + " on " + to_part;
  }
  return object;
}

std::vector<TrialSpec> standardTrials() {
  std::vector<TrialSpec> out;
  const std::vector<std::string> parts{"tablel", "tablem", "tabler"};
  for (const auto& from : parts) {
    for (const auto& to : parts) {
      if (from != to) out.push_back({TrialSpec::Kind::BoxToPart, "whiteB", from, to, ""});
    }
  }
  // onto another box standing on tablem, from either outer part and with each box once on top
  out.push_back({TrialSpec::Kind::BoxOnBox, "whiteB", "tablel", "", "blueB"});
  out.push_back({TrialSpec::Kind::BoxOnBox, "greenB", "tabler", "", "whiteB"});
  out.push_back({TrialSpec::Kind::BoxOnBox, "blueB", "tablel", "", "greenB"});
  out.push_back({TrialSpec::Kind::ContainerBySide, "bottle", "tablel", "tablem", ""});
  out.push_back({TrialSpec::Kind::ContainerBySide, "whiteC", "tabler", "tablem", ""});
  out.push_back({TrialSpec::Kind::Pour, "bottle", "tablel", "tablem", "whiteC"});
  return out;
}

TrialOutcome runTrial(const Model& model, const TrialSpec& spec, std::uint64_t seed,
                      const std::function<void(const World&, const Robot&)>& observer) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto jitter = [&](double a) { return a * unit(rng); };

  World world(model);
  Robot robot(model);
  if (observer) {
    robot.setObserver([&observer, &robot](const World& w) { observer(w, robot); });
  }
  JointVector q = robot.arm().config().posture;
  for (double& v : q) v += jitter(0.1);
  setArmConfiguration(world, robot.arm().layout(), q);

  TrialOutcome outcome;
  const Eigen::Vector3d start = partCentre(spec.from_part) + Eigen::Vector3d(jitter(0.02), jitter(0.02), 0.0);
  const double start_yaw = jitter(0.4);
  Eigen::Vector3d goal;
  ScriptResult script;
  const bool boxes = spec.kind == TrialSpec::Kind::BoxToPart || spec.kind == TrialSpec::Kind::BoxOnBox;
  if (boxes) {
    const double half = 0.025;
    // the other boxes stand out of the way: side by side on a part the trial does not use
    const std::string spare = spec.kind == TrialSpec::Kind::BoxOnBox ? otherPart(spec.from_part, "tablem")
                                                                      : otherPart(spec.from_part, spec.to_part);
    std::vector<std::string> others;
    for (const char* b : {"whiteB", "blueB", "greenB"}) {
      if (spec.object != b && spec.onto != b) others.emplace_back(b);
    }
    world.setBodyPose(spec.object, upright(start + Eigen::Vector3d(0, 0, half), start_yaw));
    if (spec.kind == TrialSpec::Kind::BoxOnBox) {
      const Eigen::Vector3d base = partCentre("tablem") + Eigen::Vector3d(jitter(0.02), jitter(0.02), half);
      world.setBodyPose(spec.onto, upright(base, jitter(0.4)));
      goal = base + Eigen::Vector3d(0, 0, 2.0 * half);
    } else {
      goal = partCentre(spec.to_part) + Eigen::Vector3d(jitter(0.015), jitter(0.015), half);
    }
    for (std::size_t i = 0; i < others.size(); ++i) {
      const double x = i == 0 ? -0.09 : 0.09;
      world.setBodyPose(others[i], upright(partCentre(spare) + Eigen::Vector3d(x, 0, half), 0.0));
    }
    robot.wait(world, 0.3);
    script = pickFromTop(world, robot, spec.object);
    if (script.ok) script = placeFromTop(world, robot, goal);
  } else if (spec.kind == TrialSpec::Kind::Pour) {
    // the bottle with its water on one part, the cup upright on another, the red cup out of the way
    const Water water(model);
    const std::string spare = otherPart(spec.from_part, spec.to_part);
    world.setBodyPose(spec.object, upright(start, start_yaw));
    goal = partCentre(spec.to_part) + Eigen::Vector3d(jitter(0.02), jitter(0.02), 0.0);
    world.setBodyPose(spec.onto, upright(goal, jitter(0.4)));
    for (const char* b : {"whiteC", "redC"}) {
      if (spec.onto != b) world.setBodyPose(b, upright(partCentre(spare), 0.0));
    }
    water.fill(world, spec.object);
    robot.wait(world, 0.5);
    script = pickFromSide(world, robot, spec.object, approachYaw(spec.from_part, spec.to_part), 0.10);
    if (script.ok) script = pourInto(world, robot, spec.onto);
    robot.wait(world, 1.0);
    outcome.simulated_time = world.time();
    outcome.beads_delivered = water.countInside(world, spec.onto);
    const Pose cup = world.bodyPose(spec.onto);
    std::string why;
    if (!script.ok) why = "script: " + script.failure;
    else if (tilt(cup) > 5.0 * std::numbers::pi / 180.0) why = "knocked the cup over";
    else if (outcome.beads_delivered < (4 * water.count()) / 5)
      why = "only " + std::to_string(outcome.beads_delivered) + " of " + std::to_string(water.count()) + " beads in the cup";
    outcome.success = why.empty();
    outcome.failure = why;
    return outcome;
  } else {
    // containers: the cups stand out of the way on the part the trial does not use; the bottle
    // keeps its water
    const std::string spare = otherPart(spec.from_part, spec.to_part);
    const Water water(model);
    std::vector<std::string> others;
    for (const char* b : {"bottle", "whiteC", "redC"}) {
      if (spec.object != b) others.emplace_back(b);
    }
    world.setBodyPose(spec.object, upright(start, start_yaw));
    for (std::size_t i = 0; i < others.size(); ++i) {
      const double x = i == 0 ? -0.09 : 0.09;
      world.setBodyPose(others[i], upright(partCentre(spare) + Eigen::Vector3d(x, 0, 0.0), 0.0));
    }
    water.fill(world, "bottle");
    robot.wait(world, 0.5);
    goal = partCentre(spec.to_part) + Eigen::Vector3d(jitter(0.015), jitter(0.015), 0.0);
    // pads high enough that the wrist (a 5.5 cm sphere 18 cm behind the pads) clears the table
    const double height = spec.object == "bottle" ? 0.10 : 0.068;
    script = pickFromSide(world, robot, spec.object, approachYaw(spec.from_part, spec.to_part), height);
    if (script.ok) script = placeFromSide(world, robot, goal);
  }
  robot.wait(world, 1.0);
  outcome.simulated_time = world.time();

  // judged from physics only: where the object ended up, standing, at rest, let go
  const int body = model.bodyId(spec.object);
  const Pose final_pose = world.bodyPose(body);
  outcome.placement_error = (final_pose.position - goal).head<2>().norm();
  const int support = spec.kind == TrialSpec::Kind::BoxOnBox ? model.bodyId(spec.onto) : model.bodyId(spec.to_part);
  std::string why;
  if (!script.ok) why = "script: " + script.failure;
  else if (robot.gripper().graspedBody(world) == body) why = "still held";
  else if (!world.inContact(body, support)) why = "not on " + model.bodyName(support);
  else if (tilt(final_pose) > 5.0 * std::numbers::pi / 180.0) why = "not upright";
  else if (outcome.placement_error > 0.02) why = "off target by " + std::to_string(outcome.placement_error) + " m";
  else if (world.bodyVelocity(body).linear.norm() > 0.01) why = "still moving";
  else if (spec.kind == TrialSpec::Kind::BoxOnBox &&
           !world.inContact(model.bodyId(spec.onto), model.bodyId("tablem"))) why = "knocked the lower box off";
  outcome.success = why.empty();
  outcome.failure = why;
  return outcome;
}

}  // namespace octamp::sim
