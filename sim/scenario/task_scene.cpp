#include "sim/scenario/task_scene.hpp"

#include "sim/world/error.hpp"

namespace octamp::sim {

namespace {

Model compile(const scenario::ScenarioSpec& spec) {
  try {
    return Model::fromFile(spec.scene);
  } catch (const SimError& e) {
    throw scenario::ScenarioError(spec.file + ": error: scene '" + spec.scene.string() + "' does not load: " + e.what());
  }
}

}  // namespace

TaskScene::TaskScene(scenario::ScenarioSpec spec)
    : spec_(std::move(spec)), model_(compile(spec_)), layout_(ArmLayout::find(model_)), gripper_(model_),
      water_(model_), body_name_(static_cast<std::size_t>(model_.raw()->nbody)) {
  auto body = [&](const std::string& name, const std::string& what) {
    const int id = model_.findId(mjOBJ_BODY, name);
    if (id < 0)
      throw scenario::ScenarioError(spec_.file + ": error: " + what + " body '" + name + "' is not in the scene '" +
                                    spec_.scene.string() + "'");
    return id;
  };
  for (const auto& o : spec_.objects) {
    const int id = body(o.body, "object '" + o.name + "':");
    object_body_.push_back(id);
    body_name_[static_cast<std::size_t>(id)] = o.name;
  }
  World probe(model_);  // the parts are static: read their extent once from the model's pose
  for (const int id : object_body_) {
    try {
      object_geometry_.push_back(objectGeometry(probe, id));
    } catch (const SimError& e) {
      throw scenario::ScenarioError(spec_.file + ": error: object body '" + model_.name(mjOBJ_BODY, id) + "': " + e.what());
    }
  }
  for (const auto& p : spec_.table_parts) {
    const int id = body(p, "table part");
    part_body_.push_back(id);
    body_name_[static_cast<std::size_t>(id)] = p;
    const AlignedBox box = probe.worldBoundingBox(id);
    part_region_.push_back({p, Eigen::AlignedBox2d(box.min().head<2>(), box.max().head<2>())});
    part_top_.push_back(box.max().z());
  }
  body_name_[static_cast<std::size_t>(layout_.gripper_body)] = "hand";
  for (int f : layout_.finger_body) body_name_[static_cast<std::size_t>(f)] = "hand";
  if (!spec_.water_container.empty()) (void)containerCavity(model_, spec_.water_container);
}

int TaskScene::objectBody(const std::string& name) const {
  for (std::size_t i = 0; i < spec_.objects.size(); ++i)
    if (spec_.objects[i].name == name) return object_body_[i];
  throw scenario::ScenarioError(spec_.file + ": error: unknown object '" + name + "'");
}

const ObjectGeometry& TaskScene::geometry(const std::string& name) const {
  for (std::size_t i = 0; i < spec_.objects.size(); ++i)
    if (spec_.objects[i].name == name) return object_geometry_[i];
  throw scenario::ScenarioError(spec_.file + ": error: unknown object '" + name + "'");
}

int TaskScene::partBody(const std::string& name) const {
  for (std::size_t i = 0; i < spec_.table_parts.size(); ++i)
    if (spec_.table_parts[i] == name) return part_body_[i];
  throw scenario::ScenarioError(spec_.file + ": error: unknown table part '" + name + "'");
}

const predicates::TablePartRegion& TaskScene::partRegion(const std::string& name) const {
  for (const auto& r : part_region_)
    if (r.name == name) return r;
  throw scenario::ScenarioError(spec_.file + ": error: unknown table part '" + name + "'");
}

double TaskScene::partTop(const std::string& name) const {
  for (std::size_t i = 0; i < spec_.table_parts.size(); ++i)
    if (spec_.table_parts[i] == name) return part_top_[i];
  throw scenario::ScenarioError(spec_.file + ": error: unknown table part '" + name + "'");
}

predicates::Observation TaskScene::observe(const World& world) const {
  predicates::Observation o;
  o.parts = part_region_;
  o.table_name = "table";  // every table contact names its part body, so this name is unused
  o.hand_name = "hand";
  for (std::size_t i = 0; i < spec_.objects.size(); ++i) {
    const int b = object_body_[i];
    o.objects.push_back({spec_.objects[i].name, world.bodyPose(b), world.localBoundingBox(b),
                         spec_.objects[i].holds_objects});
  }
  for (const Contact& c : world.contacts()) {
    const std::string& a = body_name_[static_cast<std::size_t>(c.body1)];
    const std::string& b = body_name_[static_cast<std::size_t>(c.body2)];
    if (a.empty() || b.empty() || a == b) continue;  // robot links, beads, the floor: not relations
    o.contacts.push_back({a, b, c.position, c.normal, -c.depth});
  }
  const int held = gripper_.graspedBody(world);
  if (held >= 0 && !body_name_[static_cast<std::size_t>(held)].empty() &&
      body_name_[static_cast<std::size_t>(held)] != "hand")
    o.held = body_name_[static_cast<std::size_t>(held)];
  o.hand_position = world.sitePose(layout_.flange_site).position;
  if (water_.count() > 0) {
    for (std::size_t i = 0; i < spec_.objects.size(); ++i) {
      const auto& body_name = spec_.objects[i].body;
      if (model_.findId(mjOBJ_GEOM, body_name + "_wall0") < 0) continue;  // not a container
      o.particles_inside.emplace_back(spec_.objects[i].name, water_.countInside(world, body_name));
    }
  }
  return o;
}

std::vector<std::string> TaskScene::readFacts(const World& world) const {
  return predicates::read_facts(observe(world), spec_.vocabulary, spec_.tolerances);
}

}  // namespace octamp::sim
