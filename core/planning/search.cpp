#include "core/planning/search.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <queue>
#include <stdexcept>
#include <tuple>

#include "core/planning/axiom_evaluator.hpp"
#include "core/planning/state_registry.hpp"
#include "core/planning/successor_generator.hpp"

namespace octamp::planning {

std::string to_string(SearchAlgorithm a) {
  switch (a) {
    case SearchAlgorithm::AStar: return "astar";
    case SearchAlgorithm::Gbfs: return "gbfs";
    case SearchAlgorithm::BreadthFirst: return "bfs";
  }
  return "?";
}

SearchAlgorithm algorithm_from_string(const std::string& s) {
  if (s == "astar") return SearchAlgorithm::AStar;
  if (s == "gbfs") return SearchAlgorithm::Gbfs;
  if (s == "bfs") return SearchAlgorithm::BreadthFirst;
  throw std::invalid_argument("unknown search '" + s + "' (expected astar, gbfs or bfs)");
}

std::string to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Unsolvable: return "unsolvable";
    case SearchStatus::LimitReached: return "limit-reached";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

/// Per-state search bookkeeping, indexed by registry id.
struct Node {
  std::int64_t g = 0;
  int h = 0;
  int parent = -1;
  int action = -1;
  bool closed = false;
};

class Search {
 public:
  Search(const GroundTask& t, const SearchConfig& c, const std::vector<ForbiddenTransition>& forbidden)
      : t_(t), c_(c), layout_(t.num_facts()), registry_(layout_.words()), succ_(t), axioms_(t),
        scratch_(static_cast<std::size_t>(layout_.words())), forbidden_(forbidden), start_(Clock::now()) {
    for (const auto& f : forbidden_) {
      if (f.action < 0 || f.action >= static_cast<int>(t.actions.size()))
        throw std::invalid_argument("forbidden transition names action " + std::to_string(f.action) + " of a task with " +
                                    std::to_string(t.actions.size()));
      if (f.facts.size() != static_cast<std::size_t>(layout_.words()))
        throw std::invalid_argument("forbidden transition's fact set has " + std::to_string(f.facts.size()) +
                                    " words, the task's states " + std::to_string(layout_.words()));
    }
    if (c.algorithm != SearchAlgorithm::BreadthFirst) {
      used_ = resolve_heuristic(c.heuristic, t);
      h_ = make_heuristic(used_, t, c.lmcut);
    }
  }

  SearchResult run() {
    SearchResult r;
    if (t_.unreachable_goal) {
      r.status = SearchStatus::Unsolvable;
      return finish(r);
    }
    std::vector<std::uint64_t> init(static_cast<std::size_t>(layout_.words()), 0);
    for (int f : t_.init) StateLayout::set(init.data(), f);
    axioms_.evaluate(init.data());
    const int root = registry_.insert(init.data()).first;
    nodes_.push_back({});
    if (is_goal(t_, init.data())) return solved(r, root);
    if (!evaluate(root)) {
      r.status = SearchStatus::Unsolvable;
      return finish(r);
    }
    r.stats = stats_;
    r.stats.initial_h = nodes_[0].h;
    initial_h_ = nodes_[0].h;
    switch (c_.algorithm) {
      case SearchAlgorithm::BreadthFirst: return breadth_first(r, root);
      case SearchAlgorithm::AStar: return best_first(r, root, true);
      case SearchAlgorithm::Gbfs: return best_first(r, root, false);
    }
    throw std::logic_error("unknown search algorithm");
  }

 private:
  bool evaluate(int id) {
    if (!h_) return true;
    ++stats_.evaluated;
    const int h = h_->compute(registry_.get(id));
    nodes_[static_cast<std::size_t>(id)].h = h;
    if (h == Heuristic::kInfinity) {
      ++stats_.dead_ends;
      return false;
    }
    return true;
  }

  bool out_of_limits(SearchResult& r, std::size_t open_bytes) {
    if (stats_.expanded >= c_.limits.max_expansions) {
      r.limit_hit = "expansions";
      return true;
    }
    // What the search itself holds grows with every state; counted exactly, not sampled from
    // the process, so a limit gives the same result on every machine.
    open_bytes_ = open_bytes;
    if (c_.limits.max_memory_bytes < std::numeric_limits<std::uint64_t>::max() &&
        memory_bytes() > c_.limits.max_memory_bytes) {
      r.limit_hit = "memory";
      return true;
    }
    // Checked on every expansion: an expansion of a large task (many successors, each
    // evaluated) can take a millisecond, so a sparser check overshoots a limit; a steady_clock
    // read costs tens of nanoseconds, and only when a time limit is set.
    if (c_.limits.max_seconds < std::numeric_limits<double>::infinity()) {
      if (std::chrono::duration<double>(Clock::now() - start_).count() > c_.limits.max_seconds) {
        r.limit_hit = "time";
        return true;
      }
    }
    return false;
  }

  // A handful of entries at most (one per action refused so far), so a scan is cheapest.
  [[nodiscard]] bool forbidden(int id, int action) const {
    if (forbidden_.empty()) return false;
    const std::uint64_t* s = registry_.get(id);
    for (const auto& f : forbidden_) {
      if (f.action != action) continue;
      bool all = true;
      for (std::size_t w = 0; w < f.facts.size() && all; ++w) all = (s[w] & f.facts[w]) == f.facts[w];
      if (all) return true;
    }
    return false;
  }

  // Generates the successor of `parent` by `action`; returns (id, is_new).
  std::pair<int, bool> generate(int parent, int action) {
    ++stats_.generated;
    const std::uint64_t* s = registry_.get(parent);
    std::copy(s, s + layout_.words(), scratch_.begin());
    apply(t_.actions[static_cast<std::size_t>(action)], s, scratch_.data());
    axioms_.evaluate(scratch_.data());  // derived facts follow the new basic ones
    const auto [id, is_new] = registry_.insert(scratch_.data());
    if (is_new) nodes_.push_back({});
    return {id, is_new};
  }

  SearchResult breadth_first(SearchResult& r, int root) {
    std::deque<int> open{root};
    nodes_[static_cast<std::size_t>(root)].closed = true;  // "seen"
    while (!open.empty()) {
      if (out_of_limits(r, open.size() * sizeof(int))) return limit(r);
      const int id = open.front();
      open.pop_front();
      ++stats_.expanded;
      succ_.applicable(registry_.get(id), ops_);
      for (int a : ops_) {
        if (forbidden(id, a)) continue;
        const auto [child, is_new] = generate(id, a);
        if (!is_new) continue;
        Node& n = nodes_[static_cast<std::size_t>(child)];
        n = {nodes_[static_cast<std::size_t>(id)].g + t_.actions[static_cast<std::size_t>(a)].cost, 0, id, a, true};
        if (is_goal(t_, registry_.get(child))) return solved(r, child);
        open.push_back(child);
      }
    }
    r.status = SearchStatus::Unsolvable;
    return finish(r);
  }

  // A* (f = g + h, ties to lower h) or greedy best-first (h only). Insertion order breaks
  // remaining ties, so the search is deterministic.
  SearchResult best_first(SearchResult& r, int root, bool astar) {
    using Entry = std::tuple<std::int64_t, int, std::uint64_t, int>;  // key, h, order, id
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    std::uint64_t order = 0;
    auto key = [&](const Node& n) -> std::int64_t { return astar ? n.g + n.h : n.h; };
    open.emplace(key(nodes_[0]), nodes_[0].h, order++, root);
    while (!open.empty()) {
      const auto [k, h, o, id] = open.top();
      open.pop();
      Node& n = nodes_[static_cast<std::size_t>(id)];
      if (n.closed || k != key(n)) continue;  // stale entry
      if (astar && is_goal(t_, registry_.get(id))) return solved(r, id);
      if (out_of_limits(r, open.size() * sizeof(Entry))) return limit(r);
      n.closed = true;
      ++stats_.expanded;
      succ_.applicable(registry_.get(id), ops_);
      const std::int64_t g = n.g;
      for (int a : ops_) {
        if (forbidden(id, a)) continue;
        const std::int64_t g_new = g + t_.actions[static_cast<std::size_t>(a)].cost;
        const auto [child, is_new] = generate(id, a);
        Node& c = nodes_[static_cast<std::size_t>(child)];
        if (is_new) {
          c.g = g_new;
          c.parent = id;
          c.action = a;
          if (!evaluate(child)) {
            c.closed = true;  // dead end: never expanded
            continue;
          }
          if (!astar && is_goal(t_, registry_.get(child))) return solved(r, child);
        } else {
          if (c.h == Heuristic::kInfinity || g_new >= c.g || !astar) continue;
          // A better path: reopen, which keeps A* optimal under inconsistent admissible h.
          c.g = g_new;
          c.parent = id;
          c.action = a;
          c.closed = false;
        }
        open.emplace(key(c), c.h, order++, child);
      }
    }
    r.status = SearchStatus::Unsolvable;
    return finish(r);
  }

  SearchResult solved(SearchResult& r, int goal) {
    r.status = SearchStatus::Solved;
    for (int id = goal; nodes_[static_cast<std::size_t>(id)].parent >= 0; id = nodes_[static_cast<std::size_t>(id)].parent)
      r.plan.push_back(nodes_[static_cast<std::size_t>(id)].action);
    std::reverse(r.plan.begin(), r.plan.end());
    r.cost = 0;
    for (int a : r.plan) r.cost += t_.actions[static_cast<std::size_t>(a)].cost;
    return finish(r);
  }

  SearchResult limit(SearchResult& r) {
    r.status = SearchStatus::LimitReached;
    return finish(r);
  }

  // The tables only grow (the open list aside, counted as of the last expansion), so their
  // size at the end is their peak.
  [[nodiscard]] std::uint64_t memory_bytes() const {
    return registry_.memory_bytes() + nodes_.capacity() * sizeof(Node) + open_bytes_;
  }

  SearchResult finish(SearchResult& r) {
    r.peak_memory_bytes = memory_bytes();
    r.heuristic = used_;
    r.stats = stats_;
    r.stats.initial_h = initial_h_;
    r.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    return r;
  }

  const GroundTask& t_;
  const SearchConfig& c_;
  StateLayout layout_;
  StateRegistry registry_;
  SuccessorGenerator succ_;
  AxiomEvaluator axioms_;
  std::unique_ptr<Heuristic> h_;
  HeuristicKind used_ = HeuristicKind::Blind;
  std::vector<Node> nodes_;
  std::vector<std::uint64_t> scratch_;
  std::vector<int> ops_;
  const std::vector<ForbiddenTransition>& forbidden_;
  SearchStatistics stats_;
  int initial_h_ = 0;
  std::uint64_t open_bytes_ = 0;
  Clock::time_point start_;
};

}  // namespace

SearchResult search(const GroundTask& task, const SearchConfig& config) { return search(task, config, {}); }

SearchResult search(const GroundTask& task, const SearchConfig& config, const std::vector<ForbiddenTransition>& forbidden) {
  return Search(task, config, forbidden).run();
}

}  // namespace octamp::planning
