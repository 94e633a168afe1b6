#include "core/predicates/predicate_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace octamp::predicates {

namespace {

std::string fact(const std::string& p, const std::string& a, const std::string& b) {
  return "(" + p + " " + a + " " + b + ")";
}

const char* relation(Side s) {
  switch (s) {
    case Side::Top: return "on";
    case Side::Bottom: return "under";
    case Side::PlusX:
    case Side::MinusX:
    case Side::PlusY:
    case Side::MinusY: return "side";
  }
  return "?";
}

/// Facts under construction, with which sides of which objects are touched.
class FactSet {
 public:
  explicit FactSet(const Vocabulary& v) : v_(v) {}

  void relate(const std::string& x, Side s, const std::string& y) {
    if (is_lateral(s) && !v_.lateral) return;
    touched_[x][static_cast<std::size_t>(s)] = true;
    facts_.insert(fact(relation(s), x, y));
  }
  void add(std::string f) { facts_.insert(std::move(f)); }
  [[nodiscard]] bool touched(const std::string& x, Side s) const {
    const auto it = touched_.find(x);
    return it != touched_.end() && it->second[static_cast<std::size_t>(s)];
  }
  [[nodiscard]] std::vector<std::string> sorted() const { return {facts_.begin(), facts_.end()}; }

 private:
  const Vocabulary& v_;
  std::set<std::string> facts_;
  std::map<std::string, std::array<bool, 6>> touched_;
};

}  // namespace

Side side_of(const geometry::Pose& world_T_object, const Eigen::Vector3d& d) {
  // The outward normals are the object's own axes; the best match is the largest component.
  const Eigen::Vector3d local = world_T_object.orientation.conjugate() * d;
  const double ax = std::abs(local.x()), ay = std::abs(local.y()), az = std::abs(local.z());
  if (az >= ax && az >= ay) return local.z() >= 0 ? Side::Top : Side::Bottom;
  if (ax >= ay) return local.x() >= 0 ? Side::PlusX : Side::MinusX;
  return local.y() >= 0 ? Side::PlusY : Side::MinusY;
}

std::vector<std::string> read_facts(const Observation& o, const Vocabulary& v, const Tolerances& t) {
  std::map<std::string, const ObservedObject*> by_name;
  for (const auto& obj : o.objects) by_name[obj.name] = &obj;
  std::set<std::string> parts;
  for (const auto& p : o.parts) parts.insert(p.name);

  FactSet facts(v);
  // Table contacts are gathered per object first: all of an object's contacts with the table
  // go to the part that holds their mean point, so an object on a part's border is not split.
  std::map<std::string, std::pair<Eigen::Vector3d, int>> on_table;  // sum of positions, count
  std::map<std::string, Eigen::Vector3d> table_direction;

  auto require_object = [&](const std::string& n) -> const ObservedObject& {
    const auto it = by_name.find(n);
    if (it == by_name.end()) throw PredicateError("contact names unknown object '" + n + "'");
    return *it->second;
  };

  for (const auto& c : o.contacts) {
    if (c.distance > t.max_contact_gap) continue;
    const bool a_hand = c.a == o.hand_name, b_hand = c.b == o.hand_name;
    if (a_hand || b_hand) continue;  // the hand relates only to what it holds (below)
    // the table, or one of its parts when each part is its own body
    const bool a_table = c.a == o.table_name || parts.count(c.a) > 0;
    const bool b_table = c.b == o.table_name || parts.count(c.b) > 0;
    if (a_table && b_table) continue;
    if (a_table || b_table) {
      const std::string& obj = a_table ? c.b : c.a;
      (void)require_object(obj);
      auto& acc = on_table.try_emplace(obj, Eigen::Vector3d::Zero(), 0).first->second;
      acc.first += c.position;
      acc.second += 1;
      // direction from the object towards the table, summed over its table contacts so that one
      // contact with a jittery normal (an edge touching first) does not decide the side alone
      table_direction.try_emplace(obj, Eigen::Vector3d::Zero()).first->second +=
          a_table ? Eigen::Vector3d(-c.normal) : c.normal;
      continue;
    }
    const ObservedObject& a = require_object(c.a);
    const ObservedObject& b = require_object(c.b);
    if (o.held && (a.name == *o.held || b.name == *o.held)) {
      // a held object brushing another is transient, not a relation the plan relies on
      continue;
    }
    facts.relate(a.name, side_of(a.pose, c.normal), b.name);
    facts.relate(b.name, side_of(b.pose, -c.normal), a.name);
  }

  std::set<std::string> occupied_parts;
  for (const auto& [name, acc] : on_table) {
    if (o.held && name == *o.held) continue;
    const Eigen::Vector3d mean = acc.first / acc.second;
    const Eigen::Vector2d xy = mean.head<2>();
    const TablePartRegion* part = nullptr;
    for (const auto& p : o.parts)
      if (p.region.contains(xy)) part = &p;
    if (!part) {
      throw PredicateError("object '" + name + "' rests on the table at (" + std::to_string(xy.x()) + ", " +
                           std::to_string(xy.y()) + ") outside every table part");
    }
    const ObservedObject& obj = *by_name.at(name);
    facts.relate(obj.name, side_of(obj.pose, table_direction.at(name)), part->name);
    facts.add(fact("on", part->name, obj.name));
    occupied_parts.insert(part->name);
  }
  for (const auto& p : o.parts)
    if (!occupied_parts.count(p.name)) facts.add(fact("on", p.name, v.air));

  // The hand: the held object's side that faces the grasp centre.
  if (o.held) {
    const ObservedObject& h = require_object(*o.held);
    const Eigen::Vector3d centre = h.pose.transform(h.local_box.center());
    facts.relate(h.name, side_of(h.pose, o.hand_position - centre), v.hand);
    facts.add(fact("in", v.hand, h.name));
  } else {
    facts.add(fact("in", v.hand, v.air));
  }

  // Containment: the top centre of B's box inside container A's box (the bottle's neck in an
  // upside-down cup covering it).
  for (const auto& a : o.objects) {
    if (!a.holds_objects) continue;
    const auto inner = Eigen::AlignedBox3d(a.local_box.min() + Eigen::Vector3d::Constant(t.containment_margin),
                                           a.local_box.max() - Eigen::Vector3d::Constant(t.containment_margin));
    for (const auto& b : o.objects) {
      if (&a == &b) continue;
      Eigen::Vector3d top = b.local_box.center();
      top.z() = b.local_box.max().z();
      const Eigen::Vector3d in_a = a.pose.inverse().transform(b.pose.transform(top));
      if (inner.contains(in_a)) facts.add(fact("in", a.name, b.name));
    }
  }
  for (const auto& [container, count] : o.particles_inside)
    if (count >= t.min_water_particles) facts.add(fact("in", container, v.water));

  // Untouched sides relate to air.
  for (const auto& obj : o.objects) {
    for (Side s : {Side::Top, Side::Bottom}) {
      if (!facts.touched(obj.name, s)) facts.add(fact(relation(s), obj.name, v.air));
    }
    if (v.lateral) {
      const bool any = facts.touched(obj.name, Side::PlusX) || facts.touched(obj.name, Side::MinusX) ||
                       facts.touched(obj.name, Side::PlusY) || facts.touched(obj.name, Side::MinusY);
      if (!any) facts.add(fact("side", obj.name, v.air));
    }
  }
  return facts.sorted();
}

}  // namespace octamp::predicates
