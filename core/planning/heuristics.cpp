#include "core/planning/heuristics.hpp"

#include <algorithm>
#include <queue>
#include <stdexcept>

namespace octamp::planning {

std::string to_string(HeuristicKind k) {
  switch (k) {
    case HeuristicKind::Blind: return "blind";
    case HeuristicKind::HMax: return "hmax";
    case HeuristicKind::LmCut: return "lmcut";
    case HeuristicKind::FF: return "ff";
  }
  return "?";
}

HeuristicKind heuristic_from_string(const std::string& s) {
  if (s == "blind") return HeuristicKind::Blind;
  if (s == "hmax") return HeuristicKind::HMax;
  if (s == "lmcut") return HeuristicKind::LmCut;
  if (s == "ff") return HeuristicKind::FF;
  throw std::invalid_argument("unknown heuristic '" + s + "' (expected blind, hmax, lmcut or ff)");
}

namespace {

constexpr int kInf = Heuristic::kInfinity;

/// The delete relaxation as unary-effect-free operator lists, with two artificial facts:
/// `true_fact` (precondition of actions that have none) and `goal_fact` (added by an
/// artificial zero-cost goal action whose preconditions are the positive goal atoms).
struct RelaxedTask {
  struct Op {
    std::vector<int> pre;
    std::vector<int> add;
    int cost = 1;
  };
  std::vector<Op> ops;
  std::vector<std::vector<int>> pre_of;     ///< fact -> ops having it as precondition
  std::vector<std::vector<int>> achievers;  ///< fact -> ops adding it
  int num_facts = 0;
  int true_fact = 0;
  int goal_fact = 0;
  int goal_op = 0;

  explicit RelaxedTask(const GroundTask& t) {
    true_fact = t.num_facts();
    goal_fact = t.num_facts() + 1;
    num_facts = t.num_facts() + 2;
    for (const auto& a : t.actions) {
      Op op{a.pre, a.add, a.cost};
      if (op.pre.empty()) op.pre.push_back(true_fact);
      ops.push_back(std::move(op));
    }
    goal_op = static_cast<int>(ops.size());
    Op g{t.goal_pos, {goal_fact}, 0};
    if (g.pre.empty()) g.pre.push_back(true_fact);
    ops.push_back(std::move(g));
    pre_of.resize(static_cast<std::size_t>(num_facts));
    achievers.resize(static_cast<std::size_t>(num_facts));
    for (int i = 0; i < static_cast<int>(ops.size()); ++i) {
      for (int f : ops[static_cast<std::size_t>(i)].pre) pre_of[static_cast<std::size_t>(f)].push_back(i);
      for (int f : ops[static_cast<std::size_t>(i)].add) achievers[static_cast<std::size_t>(f)].push_back(i);
    }
  }
};

/// Shared Dijkstra-style exploration of the relaxation: fact costs under max or sum
/// aggregation, with per-op bookkeeping reused by LM-cut (precondition choice) and FF
/// (best supporters).
class RelaxedExploration {
 public:
  enum class Aggregation { Max, Sum };

  explicit RelaxedExploration(const RelaxedTask& rt)
      : rt_(rt), fact_cost_(static_cast<std::size_t>(rt.num_facts)), supporter_(fact_cost_.size()),
        unsat_(rt.ops.size()), op_value_(rt.ops.size()), op_pcf_(rt.ops.size()) {}

  /// Runs the exploration from packed state `s` under the given op costs.
  void run(const std::uint64_t* s, int num_task_facts, const std::vector<int>& op_cost, Aggregation agg) {
    std::fill(fact_cost_.begin(), fact_cost_.end(), kInf);
    std::fill(supporter_.begin(), supporter_.end(), -1);
    for (std::size_t i = 0; i < rt_.ops.size(); ++i) {
      unsat_[i] = static_cast<int>(rt_.ops[i].pre.size());
      op_value_[i] = 0;
      op_pcf_[i] = -1;
    }
    queue_ = {};
    auto reach = [&](int f, int c, int by) {
      if (c < fact_cost_[static_cast<std::size_t>(f)]) {
        fact_cost_[static_cast<std::size_t>(f)] = c;
        supporter_[static_cast<std::size_t>(f)] = by;
        queue_.emplace(c, f);
      }
    };
    for (int f = 0; f < num_task_facts; ++f)
      if (StateLayout::test(s, f)) reach(f, 0, -1);
    reach(rt_.true_fact, 0, -1);
    while (!queue_.empty()) {
      const auto [c, f] = queue_.top();
      queue_.pop();
      if (c > fact_cost_[static_cast<std::size_t>(f)]) continue;
      for (int o : rt_.pre_of[static_cast<std::size_t>(f)]) {
        auto& v = op_value_[static_cast<std::size_t>(o)];
        if (agg == Aggregation::Max) {
          if (op_pcf_[static_cast<std::size_t>(o)] < 0 || c >= v) {
            v = c;
            op_pcf_[static_cast<std::size_t>(o)] = f;
          }
        } else {
          v += c;
        }
        if (--unsat_[static_cast<std::size_t>(o)] == 0) {
          const int total = v + op_cost[static_cast<std::size_t>(o)];
          for (int e : rt_.ops[static_cast<std::size_t>(o)].add) reach(e, total, o);
        }
      }
    }
  }

  [[nodiscard]] int cost(int f) const { return fact_cost_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] int supporter(int f) const { return supporter_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] bool op_reached(int o) const { return unsat_[static_cast<std::size_t>(o)] == 0; }
  /// Precondition of `o` with maximal h^max (valid after a Max run, for reached ops).
  [[nodiscard]] int pcf(int o) const { return op_pcf_[static_cast<std::size_t>(o)]; }

 private:
  const RelaxedTask& rt_;
  std::vector<int> fact_cost_;
  std::vector<int> supporter_;
  std::vector<int> unsat_;
  std::vector<int> op_value_;
  std::vector<int> op_pcf_;
  using Entry = std::pair<int, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
};

class BlindHeuristic final : public Heuristic {
 public:
  explicit BlindHeuristic(const GroundTask& t) : t_(t) {}
  int compute(const std::uint64_t* s) override { return is_goal(t_, s) ? 0 : 1; }
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  const GroundTask& t_;
};

class HMaxHeuristic final : public Heuristic {
 public:
  explicit HMaxHeuristic(const GroundTask& t) : t_(t), rt_(t), ex_(rt_) {
    for (const auto& op : rt_.ops) cost_.push_back(op.cost);
  }
  int compute(const std::uint64_t* s) override {
    ex_.run(s, t_.num_facts(), cost_, RelaxedExploration::Aggregation::Max);
    return ex_.cost(rt_.goal_fact);
  }
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  const GroundTask& t_;
  RelaxedTask rt_;
  RelaxedExploration ex_;
  std::vector<int> cost_;
};

class LmCutHeuristic final : public Heuristic {
 public:
  explicit LmCutHeuristic(const GroundTask& t)
      : t_(t), rt_(t), ex_(rt_), in_zone_(static_cast<std::size_t>(rt_.num_facts)),
        in_v0_(static_cast<std::size_t>(rt_.num_facts)) {
    for (const auto& op : rt_.ops) base_cost_.push_back(op.cost);
  }

  int compute(const std::uint64_t* s) override {
    cost_ = base_cost_;
    ex_.run(s, t_.num_facts(), cost_, RelaxedExploration::Aggregation::Max);
    if (ex_.cost(rt_.goal_fact) == kInf) return kInf;
    int h = 0;
    while (ex_.cost(rt_.goal_fact) != 0) {
      mark_goal_zone();
      const int m = find_cut(s);
      if (m <= 0 || cut_.empty()) break;  // cannot happen for a consistent justification graph
      h += m;
      for (int o : cut_) cost_[static_cast<std::size_t>(o)] -= m;
      ex_.run(s, t_.num_facts(), cost_, RelaxedExploration::Aggregation::Max);
    }
    return h;
  }
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  // Facts from which the goal is reached over zero-cost justification-graph edges.
  void mark_goal_zone() {
    std::fill(in_zone_.begin(), in_zone_.end(), false);
    stack_.assign(1, rt_.goal_fact);
    in_zone_[static_cast<std::size_t>(rt_.goal_fact)] = true;
    while (!stack_.empty()) {
      const int f = stack_.back();
      stack_.pop_back();
      for (int o : rt_.achievers[static_cast<std::size_t>(f)]) {
        if (!ex_.op_reached(o) || cost_[static_cast<std::size_t>(o)] != 0) continue;
        const int p = ex_.pcf(o);
        if (!in_zone_[static_cast<std::size_t>(p)]) {
          in_zone_[static_cast<std::size_t>(p)] = true;
          stack_.push_back(p);
        }
      }
    }
  }

  // Forward from the state over justification edges without entering the goal zone;
  // the ops that cross into it form the cut. Returns the cut's minimum cost.
  int find_cut(const std::uint64_t* s) {
    std::fill(in_v0_.begin(), in_v0_.end(), false);
    cut_.clear();
    stack_.clear();
    auto visit = [&](int f) {
      if (!in_v0_[static_cast<std::size_t>(f)] && !in_zone_[static_cast<std::size_t>(f)]) {
        in_v0_[static_cast<std::size_t>(f)] = true;
        stack_.push_back(f);
      }
    };
    for (int f = 0; f < t_.num_facts(); ++f)
      if (StateLayout::test(s, f)) visit(f);
    visit(rt_.true_fact);
    int m = kInf;
    while (!stack_.empty()) {
      const int f = stack_.back();
      stack_.pop_back();
      for (int o : rt_.pre_of[static_cast<std::size_t>(f)]) {
        if (!ex_.op_reached(o) || ex_.pcf(o) != f) continue;
        bool crosses = false;
        for (int e : rt_.ops[static_cast<std::size_t>(o)].add) {
          if (in_zone_[static_cast<std::size_t>(e)]) crosses = true;
          else visit(e);
        }
        if (crosses && std::find(cut_.begin(), cut_.end(), o) == cut_.end()) {
          cut_.push_back(o);
          m = std::min(m, cost_[static_cast<std::size_t>(o)]);
        }
      }
    }
    return m == kInf ? 0 : m;
  }

  const GroundTask& t_;
  RelaxedTask rt_;
  RelaxedExploration ex_;
  std::vector<int> base_cost_;
  std::vector<int> cost_;
  std::vector<char> in_zone_;
  std::vector<char> in_v0_;
  std::vector<int> stack_;
  std::vector<int> cut_;
};

class FFHeuristic final : public Heuristic {
 public:
  explicit FFHeuristic(const GroundTask& t)
      : t_(t), rt_(t), ex_(rt_), marked_(rt_.ops.size()), seen_(static_cast<std::size_t>(rt_.num_facts)) {
    for (const auto& op : rt_.ops) cost_.push_back(op.cost);
  }
  int compute(const std::uint64_t* s) override {
    ex_.run(s, t_.num_facts(), cost_, RelaxedExploration::Aggregation::Sum);
    if (ex_.cost(rt_.goal_fact) == kInf) return kInf;
    std::fill(marked_.begin(), marked_.end(), false);
    std::fill(seen_.begin(), seen_.end(), false);
    int h = 0;
    stack_.assign(1, rt_.goal_fact);
    while (!stack_.empty()) {
      const int f = stack_.back();
      stack_.pop_back();
      if (seen_[static_cast<std::size_t>(f)]) continue;
      seen_[static_cast<std::size_t>(f)] = true;
      const int o = ex_.supporter(f);
      if (o < 0 || marked_[static_cast<std::size_t>(o)]) continue;
      marked_[static_cast<std::size_t>(o)] = true;
      h += cost_[static_cast<std::size_t>(o)];
      for (int p : rt_.ops[static_cast<std::size_t>(o)].pre) stack_.push_back(p);
    }
    return h;
  }
  [[nodiscard]] bool admissible() const override { return false; }

 private:
  const GroundTask& t_;
  RelaxedTask rt_;
  RelaxedExploration ex_;
  std::vector<int> cost_;
  std::vector<char> marked_;
  std::vector<char> seen_;
  std::vector<int> stack_;
};

}  // namespace

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundTask& task) {
  switch (kind) {
    case HeuristicKind::Blind: return std::make_unique<BlindHeuristic>(task);
    case HeuristicKind::HMax: return std::make_unique<HMaxHeuristic>(task);
    case HeuristicKind::LmCut: return std::make_unique<LmCutHeuristic>(task);
    case HeuristicKind::FF: return std::make_unique<FFHeuristic>(task);
  }
  throw std::invalid_argument("unknown heuristic kind");
}

}  // namespace octamp::planning
