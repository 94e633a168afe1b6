#include "core/planning/successor_generator.hpp"

#include <bit>

namespace octamp::planning {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task)
    : task_(&task), words_(StateLayout(task.num_facts()).words()), by_trigger_(static_cast<std::size_t>(task.num_facts())) {
  // How often each fact is a precondition: the rarest one is the most selective trigger.
  std::vector<int> use(static_cast<std::size_t>(task.num_facts()), 0);
  for (const auto& a : task.actions)
    for (int f : a.pre) ++use[static_cast<std::size_t>(f)];
  for (int i = 0; i < task.num_actions(); ++i) {
    const auto& a = task.actions[static_cast<std::size_t>(i)];
    if (a.pre.empty()) {
      always_.push_back(i);
      continue;
    }
    int best = a.pre.front();
    for (int f : a.pre)
      if (use[static_cast<std::size_t>(f)] < use[static_cast<std::size_t>(best)]) best = f;
    by_trigger_[static_cast<std::size_t>(best)].push_back(i);
  }
}

void SuccessorGenerator::applicable(const std::uint64_t* s, std::vector<int>& out) const {
  out.clear();
  for (int i : always_)
    if (is_applicable(task_->actions[static_cast<std::size_t>(i)], s)) out.push_back(i);
  for (int w = 0; w < words_; ++w) {
    std::uint64_t bits = s[w];
    while (bits) {
      const int f = w * 64 + std::countr_zero(bits);
      bits &= bits - 1;
      for (int i : by_trigger_[static_cast<std::size_t>(f)])
        if (is_applicable(task_->actions[static_cast<std::size_t>(i)], s)) out.push_back(i);
    }
  }
}

}  // namespace octamp::planning
