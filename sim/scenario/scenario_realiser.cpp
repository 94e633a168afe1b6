#include "sim/scenario/scenario_realiser.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "sim/control/robot.hpp"

namespace octamp::sim {

namespace {

/// Uniform in [-a, a] from a 64-bit engine, the same on every platform.
double symmetric(std::mt19937_64& rng, double a) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return (2.0 * u - 1.0) * a;
}

/// How the atoms say an object stands.
struct Placement {
  std::string support;  ///< a table part or another object
  bool inverted = false;
  bool covering = false;  ///< upside down over the support with the support's top inside it
};

}  // namespace

RealisedState ScenarioRealiser::realise(World& world, const statespace::SymbolicState& state,
                                        std::uint64_t seed) const {
  std::mt19937_64 rng(seed);
  return realise(world, state, [&rng](int /*object*/, int /*axis*/, double limit) { return symmetric(rng, limit); });
}

RealisedState ScenarioRealiser::realise(World& world, const statespace::SymbolicState& state,
                                        const FixedJitter& jitter) const {
  for (const double f : {jitter.x, jitter.y, jitter.yaw}) {
    if (!(f >= -1.0 && f <= 1.0)) {
      throw scenario::ScenarioError(scene_->spec().file + ": error: a fixed jitter is a fraction of the jitter range in [-1, 1], not " +
                                    std::to_string(f));
    }
  }
  const std::array<double, 3> fraction{jitter.x, jitter.y, jitter.yaw};
  const bool alternate = jitter.alternate;
  return realise(world, state, [fraction, alternate](int object, int axis, double limit) {
    const double sign = alternate && object % 2 == 1 ? -1.0 : 1.0;
    return sign * fraction[static_cast<std::size_t>(axis)] * limit;
  });
}

RealisedState ScenarioRealiser::realise(World& world, const statespace::SymbolicState& state,
                                        const Perturbation& perturb) const {
  const TaskScene& scene = *scene_;
  const auto& spec = scene.spec();
  const std::set<std::string> parts(spec.table_parts.begin(), spec.table_parts.end());
  std::set<std::string> objects;
  for (const auto& o : spec.objects) objects.insert(o.name);

  // Read the support of every object off the atoms, walking up from the parts: what rests on
  // S touches S's upper side, and which of its own sides does that tells its orientation. An
  // object's upper side is its top when upright and its bottom when upside down, so nested
  // upside-down cups ((under d c) (on c d)) resolve as well as stacks of boxes.
  const std::set<std::string> atoms(state.atoms.begin(), state.atoms.end());
  auto holds = [&](const std::string& p, const std::string& x, const std::string& y) {
    return atoms.count("(" + p + " " + x + " " + y + ")") > 0;
  };
  std::map<std::string, Placement> placement;
  std::vector<std::pair<std::string, bool>> frontier;  // (support, is an inverted object)
  for (const auto& part : spec.table_parts) frontier.emplace_back(part, false);
  while (!frontier.empty()) {
    const auto [support, support_inverted] = frontier.back();
    frontier.pop_back();
    const bool is_part = parts.count(support) > 0;
    for (const auto& x : objects) {
      if (placement.count(x)) continue;
      if (!is_part && holds("in", x, support)) {
        placement[x] = {support, true, true};  // covering: upside down over the support's top
      } else {
        // x rests on `support` when the support's upper side touches x
        const bool on_upper = is_part || !support_inverted ? holds("on", support, x) : holds("under", support, x);
        if (!on_upper) continue;
        if (holds("under", x, support)) placement[x] = {support, false, false};
        else if (holds("on", x, support)) placement[x] = {support, true, false};
        else continue;
      }
      frontier.emplace_back(x, placement[x].inverted);
    }
  }
  for (const auto& o : spec.objects)
    if (!placement.count(o.name))
      throw scenario::ScenarioError(spec.file + ": error: the state gives object '" + o.name +
                                    "' nothing to stand on (held objects cannot be realised at rest)");

  world.reset();
  const ArmLayout& arm = scene.arm();
  setArmConfiguration(world, arm, ControllerConfig{}.posture);

  std::map<std::string, Pose> placed;
  std::map<std::string, double> top_of;  // world height of each placed object's upper surface
  // Place supports before what stands on them; parts are always ready.
  std::vector<std::string> order;
  std::set<std::string> done(parts.begin(), parts.end());
  while (order.size() < placement.size()) {
    bool progressed = false;
    for (const auto& [name, pl] : placement) {
      if (done.count(name) || !done.count(pl.support)) continue;
      order.push_back(name);
      done.insert(name);
      progressed = true;
    }
    if (!progressed)
      throw scenario::ScenarioError(spec.file + ": error: the state's supports form a cycle");
  }
  const auto& rnd = spec.randomisation;
  int index = 0;  // of the object in placement order, for perturbations that alternate
  for (const auto& name : order) {
    const int object = index++;
    const Placement& pl = placement.at(name);
    const int body = scene.objectBody(name);
    const AlignedBox local = world.localBoundingBox(body);
    Eigen::Vector2d xy;
    double support_top;
    if (parts.count(pl.support)) {
      xy = scene.partRegion(pl.support).region.center();
      // one statement per draw: the order of a call's arguments is unspecified in C++, and the
      // seeded draws must come in the same order with every compiler
      const double dx = perturb(object, 0, rnd.position_jitter);
      const double dy = perturb(object, 1, rnd.position_jitter);
      xy += Eigen::Vector2d(dx, dy);
      support_top = scene.partTop(pl.support);
    } else {
      xy = placed.at(pl.support).position.head<2>();
      // stacked boxes get a little of the jitter; a covering cup is centred on the bottle's mouth,
      // and a cup nested on a cup on the lower one's bottom: the cups' square bottom plates and
      // rims stand in for discs, and with an offset the lower plate's edge meets the upper cup's
      // walls sideways, which reads as a lateral contact
      if (!pl.covering && !spec.object(name).holds_objects) {
        const double dx = perturb(object, 0, rnd.position_jitter / 2);
        const double dy = perturb(object, 1, rnd.position_jitter / 2);
        xy += Eigen::Vector2d(dx, dy);
      }
      support_top = top_of.at(pl.support);
    }
    double yaw = perturb(object, 2, rnd.yaw_jitter_deg * std::numbers::pi / 180.0);
    if (!parts.count(pl.support) && !pl.covering && spec.object(name).holds_objects) {
      // a nested cup takes the yaw of the cup below: the square plates that stand in for the
      // round bottom and rim only meet flat when aligned (a corner reaches past the other cup's
      // inner wall); the draw above still happens, so later draws do not shift
      const Eigen::Matrix3d below = placed.at(pl.support).orientation.toRotationMatrix();
      yaw = std::atan2(below(1, 0), below(0, 0));
    }
    Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    double z;
    if (!pl.inverted) {
      z = support_top - local.min().z() + rnd.drop_height;
      top_of[name] = z + local.max().z();
    } else {
      q = q * Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
      if (pl.covering) {
        // the cup's inner floor rests on the support's top: it sits `floor` above the cup's origin
        const Cavity cav = containerCavity(scene.model(), spec.object(name).body);
        z = support_top + cav.floor + rnd.drop_height;
      } else {
        z = support_top + local.max().z() + rnd.drop_height;
      }
      top_of[name] = z - local.min().z();
    }
    const Pose pose{Eigen::Vector3d(xy.x(), xy.y(), z), q};
    world.setBodyPose(spec.object(name).body, pose);
    placed[name] = pose;
  }
  if (!spec.water_container.empty()) scene.water().fill(world, spec.water_container);

  Robot robot(scene.model());
  robot.arm().holdCurrent(world);
  const double t0 = world.time();
  robot.wait(world, rnd.settle_time);

  RealisedState r;
  r.intended = state.atoms;
  std::sort(r.intended.begin(), r.intended.end());
  r.observed = scene.readFacts(world);
  r.settled_time = world.time() - t0;
  return r;
}

}  // namespace octamp::sim
