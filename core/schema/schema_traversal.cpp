#include "core/schema/schema_traversal.hpp"

#include <limits>
#include <stdexcept>

namespace octamp::schema {

namespace {

bool done(const Behaviour& b, const ConditionSet& truths) {
  return !b.post_conditions.empty() && truths.contains_all(b.post_conditions);
}

const Behaviour* descend(const Behaviour& node, const ConditionSet& truths) {
  if (node.is_leaf()) return &node;
  // visit runnable children by decreasing emphasis without sorting (children are few): each
  // round takes the best child ranked strictly after the previous pick in (emphasis, order)
  double last_emphasis = std::numeric_limits<double>::infinity();
  std::size_t last_index = 0;
  bool first_round = true;
  while (true) {
    const Behaviour* best = nullptr;
    std::size_t best_index = 0;
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      const Behaviour& c = node.children[i];
      const bool after_last = first_round || c.emphasis < last_emphasis ||
                              (c.emphasis == last_emphasis && i > last_index);
      if (!after_last || (best && c.emphasis <= best->emphasis)) continue;
      if (done(c, truths) || !truths.contains_all(c.releasers)) continue;
      best = &c;
      best_index = i;
    }
    if (!best) return nullptr;
    if (const Behaviour* leaf = descend(*best, truths)) return leaf;
    last_emphasis = best->emphasis;
    last_index = best_index;
    first_round = false;
  }
}

void update_emphasis(Behaviour& b, const Pose& hand, std::span<const ObjectObservation> seen, double scale) {
  b.emphasis = 0.0;
  for (const auto& o : seen)
    if (o.name == b.object) b.emphasis = emphasis_from_distance((hand.position - o.pose.position).norm(), scale);
  for (auto& c : b.children) update_emphasis(c, hand, seen, scale);
}

bool path_to(const Behaviour& node, const Behaviour* target, std::vector<std::size_t>& path) {
  if (&node == target) return true;
  for (std::size_t i = 0; i < node.children.size(); ++i) {
    path.push_back(i);
    if (path_to(node.children[i], target, path)) return true;
    path.pop_back();
  }
  return false;
}

}  // namespace

TraversalResult traverse(const Behaviour& root, const ConditionSet& truths) {
  if (done(root, truths)) return {TraversalStatus::Done, nullptr};
  if (!truths.contains_all(root.releasers)) return {TraversalStatus::Blocked, nullptr};
  const Behaviour* leaf = descend(root, truths);
  // a root without children (an abstract schema) has nothing to execute
  if (!leaf || leaf == &root) return {TraversalStatus::Blocked, nullptr};
  return {TraversalStatus::Active, leaf};
}

double emphasis_from_distance(double distance, double scale) {
  if (!(scale > 0.0)) throw std::invalid_argument("emphasis scale must be positive");
  return scale / (scale + std::max(0.0, distance));
}

const char* to_string(ExecutionStatus s) {
  switch (s) {
    case ExecutionStatus::Running: return "running";
    case ExecutionStatus::Succeeded: return "succeeded";
    case ExecutionStatus::Preempted: return "preempted";
    case ExecutionStatus::Blocked: break;
  }
  return "blocked";
}

const char* to_string(PreemptionCause c) {
  switch (c) {
    case PreemptionCause::ObjectLost: return "object-lost";
    case PreemptionCause::OutOfReach: return "out-of-reach";
    case PreemptionCause::None: break;
  }
  return "none";
}

SchemaExecution::SchemaExecution(Schema schema, ExecutionConfig config, ConditionSet initial)
    : schema_(std::move(schema)), config_(std::move(config)), truths_(std::move(initial)) {
  if (!(config_.emphasis_scale > 0.0)) throw std::invalid_argument("SchemaExecution: emphasis scale must be positive");
}

ExecutionStatus SchemaExecution::tick(const Pose& end_effector, std::span<const ObjectObservation> seen) {
  if (status_ == ExecutionStatus::Preempted || status_ == ExecutionStatus::Succeeded) return status_;
  has_active_ = false;
  update_emphasis(schema_.root, end_effector, seen, config_.emphasis_scale);

  const ObjectObservation* target = nullptr;
  for (const auto& o : seen)
    if (o.name == schema_.root.object) target = &o;
  if (!schema_.root.object.empty()) {
    if (!target) {
      status_ = ExecutionStatus::Preempted;
      cause_ = PreemptionCause::ObjectLost;
      return status_;
    }
    if ((target->pose.position - config_.reach_centre).norm() > config_.reach_radius) {
      status_ = ExecutionStatus::Preempted;
      cause_ = PreemptionCause::OutOfReach;
      return status_;
    }
  }

  const TraversalResult r = traverse(schema_, truths_);
  switch (r.status) {
    case TraversalStatus::Active:
      active_path_.clear();
      has_active_ = path_to(schema_.root, r.leaf, active_path_);
      status_ = ExecutionStatus::Running;
      break;
    case TraversalStatus::Done: status_ = ExecutionStatus::Succeeded; break;
    case TraversalStatus::Blocked: status_ = ExecutionStatus::Blocked; break;
  }
  return status_;
}

const Behaviour* SchemaExecution::active_leaf() const {
  if (!has_active_) return nullptr;
  const Behaviour* b = &schema_.root;
  for (const std::size_t i : active_path_) b = &b->children[i];
  return b;
}

void SchemaExecution::complete_active_leaf() {
  const Behaviour* leaf = active_leaf();
  if (status_ != ExecutionStatus::Running || !leaf)
    throw std::logic_error(std::string("complete_active_leaf: schema '") + schema_.label() + "' is " +
                           to_string(status_) + ", no leaf is running");
  for (const auto& c : leaf->post_conditions) truths_.insert(c);
  has_active_ = false;
}

}  // namespace octamp::schema
