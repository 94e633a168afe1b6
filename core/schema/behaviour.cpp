#include "core/schema/behaviour.hpp"

#include <algorithm>

namespace octamp::schema {

ConditionSet::ConditionSet(std::initializer_list<Condition> items) {
  for (const auto& c : items) insert(c);
}

void ConditionSet::insert(const Condition& c) {
  const auto it = std::lower_bound(items_.begin(), items_.end(), c);
  if (it == items_.end() || *it != c) items_.insert(it, c);
}

void ConditionSet::erase(std::string_view c) {
  const auto it = std::lower_bound(items_.begin(), items_.end(), c, std::less<>{});
  if (it != items_.end() && *it == c) items_.erase(it);
}

bool ConditionSet::contains(std::string_view c) const {
  return std::binary_search(items_.begin(), items_.end(), c, std::less<>{});
}

bool ConditionSet::contains_all(const std::vector<Condition>& all) const {
  return std::all_of(all.begin(), all.end(), [this](const Condition& c) { return contains(c); });
}

bool same_schema_node(const Behaviour& a, const Behaviour& b) {
  if (a.label != b.label || a.object != b.object || a.releasers != b.releasers ||
      a.post_conditions != b.post_conditions || a.gripper_at_end != b.gripper_at_end ||
      a.children.size() != b.children.size() || a.primitive.has_value() != b.primitive.has_value())
    return false;
  if (a.primitive && motion::serialize(*a.primitive) != motion::serialize(*b.primitive)) return false;
  for (std::size_t i = 0; i < a.children.size(); ++i)
    if (!same_schema_node(a.children[i], b.children[i])) return false;
  return true;
}

namespace {

void collect_leaves(const Behaviour& b, std::vector<const Behaviour*>& out) {
  if (b.is_leaf()) {
    out.push_back(&b);
    return;
  }
  for (const auto& c : b.children) collect_leaves(c, out);
}

const Behaviour* find_in(const Behaviour& b, std::string_view label) {
  if (b.label == label) return &b;
  for (const auto& c : b.children)
    if (const auto* f = find_in(c, label)) return f;
  return nullptr;
}

}  // namespace

std::vector<const Behaviour*> Schema::leaves() const {
  std::vector<const Behaviour*> out;
  if (!root.is_leaf()) collect_leaves(root, out);
  return out;
}

bool Schema::is_grounded() const {
  const auto l = leaves();
  return !l.empty() && std::all_of(l.begin(), l.end(), [](const Behaviour* b) { return b->primitive.has_value(); });
}

const Behaviour* Schema::find(std::string_view label) const { return find_in(root, label); }

namespace {

void rename(Behaviour& b, const std::string& from, const std::string& to) {
  auto fix = [&](std::vector<Condition>& conditions) {
    for (auto& c : conditions) {
      // a segment's done condition names its own node: "label(from).done" -> "label(to).done"
      const std::string old_suffix = "(" + from + ").done";
      if (c.size() > old_suffix.size() && c.compare(c.size() - old_suffix.size(), old_suffix.size(), old_suffix) == 0)
        c = c.substr(0, c.size() - old_suffix.size()) + "(" + to + ").done";
    }
  };
  if (b.object == from) b.object = to;
  fix(b.releasers);
  fix(b.post_conditions);
  for (auto& c : b.children) rename(c, from, to);
}

}  // namespace

Schema bind_target(const Schema& schema, const std::string& target) {
  Schema out = schema;
  if (schema.root.object != target) rename(out.root, schema.root.object, target);
  return out;
}

}  // namespace octamp::schema
