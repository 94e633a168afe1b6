#include "core/planning/lmcut.hpp"

#include <algorithm>
#include <iterator>
#include <span>
#include <stdexcept>

#include "core/planning/heuristics_testing.hpp"
#include "core/planning/relaxation.hpp"

namespace octamp::planning::detail {

namespace {

/// The fact stack of LM-cut's graph walks, its storage kept across evaluations. push() is a
/// compare and a store that the hot loops inline; the rare grow() is kept out of line so that
/// they stay small (std::vector::push_back in their place costs more instructions).
class FactStack {
 public:
  FactStack() = default;
  FactStack(const FactStack&) = delete;  // it points into its own storage
  FactStack& operator=(const FactStack&) = delete;

  void push(int f) {
    if (top_ == end_) grow();
    *top_++ = f;
  }
  int pop() { return *--top_; }
  [[nodiscard]] bool empty() const { return top_ == begin_; }
  void clear() { top_ = begin_; }

 private:
  [[gnu::noinline]] void grow() {
    const auto size = static_cast<std::size_t>(top_ - begin_);
    items_.resize(2 * size + 64);
    begin_ = items_.data();
    top_ = begin_ + size;
    end_ = begin_ + items_.size();
  }
  std::vector<int> items_;
  int* begin_ = nullptr;
  int* top_ = nullptr;
  int* end_ = nullptr;
};

/// LM-cut with incremental h^max: after each cut only costs decrease, so h^max values are
/// lowered by propagating from the cut's effects instead of being recomputed from scratch
/// (the same idea as Fast Downward's implementation, written for octamp's relaxed task).
///
/// Conditional effects. An action's relaxed operators are its effects, and a cut is a set of
/// them. Charging the cut to every operator of the action (PerAction) also cheapens effects
/// outside the cut, which later cuts then find paid for, and the sum can fall below h^max.
/// Context splitting (after Röger, Pommerening & Helmert 2014) charges it only where it is
/// owed: every relaxed plan applies the action of some cut operator k in a state where k
/// fires, so within the evaluation the action (or a piece of it already split) with cut
/// operators K becomes two pieces. The piece applied where some k in K fires (the context,
/// the disjunction of their preconditions) pays m; it holds K, the operators whose
/// precondition includes some k's (they fire only there), and, for each other operator o
/// and each k, a copy of o with precondition pre(o) ∪ pre(k). The piece applied elsewhere
/// keeps the cost and holds those other operators as they were (the negated context, which
/// a delete relaxation cannot test, is dropped: a further relaxation). An application of the
/// action is in exactly one piece, so the cuts charged to it never sum above its cost: the
/// sum stays admissible. Every operator that pays m has a precondition at least as costly
/// as some cut operator's, so a cut lowers h^max of the goal by at most m and the sum
/// dominates h^max without a max. It does not dominate PerAction state by state: the two
/// find different cuts after the first (docs/planner.md has a miconic example), so
/// BestOfBoth (on request; PerAction is the default) runs both cut loops from one h^max
/// exploration and returns the larger.
/// Without conditional effects a piece is one operator and nothing splits: the values are
/// those of plain LM-cut.
class LmCutHeuristic final : public RelaxationHeuristic {
 public:
  // max_copies < 0: the default cap
  LmCutHeuristic(const GroundTask& t, LmCutConditionalEffects mode, int max_copies)
      : RelaxationHeuristic(t), base_ops_(static_cast<int>(rt_.ops.size())),
        num_owners_(static_cast<int>(rt_.ops_of_owner.size())),
        both_(mode == LmCutConditionalEffects::BestOfBoth),
        split_(mode != LmCutConditionalEffects::PerAction && !rt_.one_op_per_owner),
        h_(static_cast<std::size_t>(rt_.num_facts)), maxpre_(rt_.ops.size()), pcf_(rt_.ops.size()),
        reached_(rt_.ops.size(), 0), in_zone_(static_cast<std::size_t>(rt_.num_facts)),
        in_v0_(static_cast<std::size_t>(rt_.num_facts)), in_cut_(rt_.ops.size(), 0),
        owner_seen_(rt_.ops_of_owner.size(), 0) {
    if (!split_) return;
    extra_pre_of_.resize(static_cast<std::size_t>(rt_.num_facts));
    extra_achievers_.resize(static_cast<std::size_t>(rt_.num_facts));
    fact_has_extra_.assign(static_cast<std::size_t>(rt_.num_facts), 0);
    for (const auto& op : rt_.ops) owner_of_op_.push_back(op.owner);
    for (const auto& ops : rt_.ops_of_owner)
      owner_cost_.push_back(ops.empty() ? 0 : base_cost_[static_cast<std::size_t>(ops.front())]);
    piece_listed_.assign(rt_.ops_of_owner.size(), 0);
    piece_seen_.assign(rt_.ops_of_owner.size(), 0);
    // A cut of n operators of a piece with r others adds up to n * r copies, and later cuts
    // may split the copies again; past this many per evaluation a piece is charged whole
    // (PerAction's rule for it, still admissible) and the result is kept above h^max.
    max_extra_ops_ = max_copies >= 0 ? max_copies : std::max(4096, 8 * base_ops_);
  }

  int compute(const std::uint64_t* s) override {
    if (split_) reset_splits();
    cost_ = base_cost_;
    ex_.run(s, t_.num_facts(), cost_, RelaxedExploration::Aggregation::Max);
    const int hmax = ex_.cost(rt_.goal_fact);
    if (hmax == kInf) return kInf;
    if (!split_) return std::max(cuts(s, false), hmax);
    const int context = cuts(s, true);
    if (!both_) return fell_back_ ? std::max(context, hmax) : context;
    // without a split every cut was charged to whole actions, as PerAction charges them: its
    // loop would find the same cuts
    if (!split_any_) return fell_back_ ? std::max(context, hmax) : context;
    reset_splits();
    cost_ = base_cost_;
    return std::max({context, cuts(s, false), hmax});
  }
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  // The cut loop from the h^max exploration ex_ holds, under the costs in cost_: the sum of
  // the cuts, charged by splitting contexts or per action. PerAction lowers operators outside
  // the cut too, so with conditional effects its sum can fall below h^max (the caller takes
  // the larger); context splitting cannot, unless a piece was charged whole (fell_back_).
  int cuts(const std::uint64_t* s, bool split) {
    for (int f = 0; f < rt_.num_facts; ++f) h_[static_cast<std::size_t>(f)] = ex_.cost(f);
    for (int o = 0; o < base_ops_; ++o) {
      reached_[static_cast<std::size_t>(o)] = ex_.op_reached(o);
      if (reached_[static_cast<std::size_t>(o)]) {
        pcf_[static_cast<std::size_t>(o)] = ex_.pcf(o);
        maxpre_[static_cast<std::size_t>(o)] = h_[static_cast<std::size_t>(ex_.pcf(o))];
      }
    }
    int h = 0;
    if (rt_.one_op_per_owner) {
      while (h_[static_cast<std::size_t>(rt_.goal_fact)] != 0) {
        mark_goal_zone<false>();
        const int m = find_cut<false>(s);
        if (m <= 0 || cut_.empty()) break;  // cannot happen for a consistent justification graph
        h += m;
        for (int o : cut_) cost_[static_cast<std::size_t>(o)] -= m;
        lower_hmax<false>(cut_);
      }
      return h;
    }
    while (h_[static_cast<std::size_t>(rt_.goal_fact)] != 0) {
      // the copies that splits add are only walked once there are any
      const bool extra = !extra_src_.empty();
      extra ? mark_goal_zone<true>() : mark_goal_zone<false>();
      const int m = extra ? find_cut<true>(s) : find_cut<false>(s);
      if (m <= 0 || cut_.empty()) break;  // cannot happen for a consistent justification graph
      h += m;
      lowered_.clear();
      split ? charge_split(m) : charge_per_action(m);
    }
    return h;
  }

  // Charges the cut m per context: each piece with operators in the cut pays where they fire.
  void charge_split(int m) {
    for (int o : cut_) {
      const int p = piece_[static_cast<std::size_t>(o)];
      if (piece_seen_[static_cast<std::size_t>(p)]) continue;
      piece_seen_[static_cast<std::size_t>(p)] = 1;
      cut_pieces_.push_back(p);
    }
    for (int p : cut_pieces_) {
      piece_seen_[static_cast<std::size_t>(p)] = 0;
      charge_piece(p, m);
    }
    cut_pieces_.clear();
    !extra_src_.empty() ? lower_hmax<true>(lowered_) : lower_hmax<false>(lowered_);
  }

  // Charges the cut m per action: it pays once and all its operators get the lowered cost.
  void charge_per_action(int m) {
    for (int o : cut_) {
      const int owner = rt_.ops[static_cast<std::size_t>(o)].owner;
      if (owner_seen_[static_cast<std::size_t>(owner)]) continue;
      owner_seen_[static_cast<std::size_t>(owner)] = 1;
      for (int x : rt_.ops_of_owner[static_cast<std::size_t>(owner)]) {
        cost_[static_cast<std::size_t>(x)] -= m;
        if (reached_[static_cast<std::size_t>(x)]) lowered_.push_back(x);
      }
    }
    for (int o : cut_) owner_seen_[static_cast<std::size_t>(rt_.ops[static_cast<std::size_t>(o)].owner)] = 0;
    lower_hmax<false>(lowered_);
  }

  [[nodiscard]] int source(int o) const { return o < base_ops_ ? o : extra_src_[static_cast<std::size_t>(o - base_ops_)]; }
  // kExtra: `o` may be a copy (the plain paths do not pay for the test)
  template <bool kExtra = true>
  [[nodiscard]] const std::vector<int>& adds(int o) const {
    if constexpr (kExtra) return rt_.ops[static_cast<std::size_t>(source(o))].add;
    return rt_.ops[static_cast<std::size_t>(o)].add;
  }
  template <bool kExtra = true>
  [[nodiscard]] std::span<const int> pre(int o) const {
    if constexpr (!kExtra) return rt_.ops[static_cast<std::size_t>(o)].pre;
    if (o < base_ops_) return rt_.ops[static_cast<std::size_t>(o)].pre;
    const auto i = static_cast<std::size_t>(o - base_ops_);
    return std::span<const int>(extra_pre_pool_).subspan(static_cast<std::size_t>(extra_pre_start_[i]),
                                                         static_cast<std::size_t>(extra_pre_start_[i + 1] - extra_pre_start_[i]));
  }
  // The operators with precondition f, or adding f: pass 0 the task's, pass 1 the copies.
  [[nodiscard]] const std::vector<int>& ops_with_pre(int f, int pass) const {
    return pass == 0 ? rt_.pre_of[static_cast<std::size_t>(f)] : extra_pre_of_[static_cast<std::size_t>(f)];
  }
  [[nodiscard]] const std::vector<int>& achievers(int f, int pass) const {
    return pass == 0 ? rt_.achievers[static_cast<std::size_t>(f)] : extra_achievers_[static_cast<std::size_t>(f)];
  }

  // Back to one piece per action, each with its own operators, as the task defines them.
  void reset_splits() {
    for (int o : cut_) in_cut_[static_cast<std::size_t>(o)] = 0;
    cut_.clear();
    for (int f : facts_with_extra_) {
      extra_pre_of_[static_cast<std::size_t>(f)].clear();
      extra_achievers_[static_cast<std::size_t>(f)].clear();
      fact_has_extra_[static_cast<std::size_t>(f)] = 0;
    }
    facts_with_extra_.clear();
    extra_src_.clear();
    extra_pre_pool_.clear();
    extra_pre_start_.assign(1, 0);
    const auto n = static_cast<std::size_t>(base_ops_);
    maxpre_.resize(n);
    pcf_.resize(n);
    reached_.resize(n);
    in_cut_.resize(n);
    piece_ = owner_of_op_;
    for (int p : listed_pieces_) piece_listed_[static_cast<std::size_t>(p)] = 0;
    listed_pieces_.clear();
    piece_cost_ = owner_cost_;
    piece_listed_.resize(static_cast<std::size_t>(num_owners_));
    piece_seen_.resize(static_cast<std::size_t>(num_owners_));
    fell_back_ = false;
    split_any_ = false;
  }

  [[nodiscard]] const std::vector<int>& ops_of_piece(int p) const {
    if (p < num_owners_ && !piece_listed_[static_cast<std::size_t>(p)]) return rt_.ops_of_owner[static_cast<std::size_t>(p)];
    return piece_ops_[static_cast<std::size_t>(p)];
  }
  // The piece's own list, which a split may then change (a piece starts with its action's).
  std::vector<int>& listed_ops(int p) {
    if (p < num_owners_ && !piece_listed_[static_cast<std::size_t>(p)]) {
      piece_listed_[static_cast<std::size_t>(p)] = 1;
      listed_pieces_.push_back(p);
      if (piece_ops_.size() <= static_cast<std::size_t>(p)) piece_ops_.resize(static_cast<std::size_t>(p) + 1);
      piece_ops_[static_cast<std::size_t>(p)] = rt_.ops_of_owner[static_cast<std::size_t>(p)];
    }
    return piece_ops_[static_cast<std::size_t>(p)];
  }

  // pre(k) ⊆ pre(o), true_fact aside (it holds everywhere): o fires only where k does.
  [[nodiscard]] bool within(int o, int k) const {
    const auto po = pre(o);
    for (int f : pre(k))
      if (f != rt_.true_fact && !std::binary_search(po.begin(), po.end(), f)) return false;
    return true;
  }

  // Charges m to the part of piece p applied where one of its cut operators fires, splitting
  // off the part applied elsewhere when there is one.
  void charge_piece(int p, int m) {
    contexts_.clear();
    stay_.clear();
    rest_.clear();
    {
      const std::vector<int>& ops = ops_of_piece(p);
      for (int o : ops) {
        if (!in_cut_[static_cast<std::size_t>(o)]) continue;
        // a context that includes another one adds nothing to their disjunction
        if (std::any_of(contexts_.begin(), contexts_.end(), [&](int k) { return within(o, k); })) continue;
        std::erase_if(contexts_, [&](int k) { return within(k, o); });
        contexts_.push_back(o);
      }
      for (int o : ops) {
        // an operator without adds needs no copy (the unconditional part of an action whose
        // effects are all conditional)
        if (in_cut_[static_cast<std::size_t>(o)] || adds(o).empty() ||
            std::any_of(contexts_.begin(), contexts_.end(), [&](int k) { return within(o, k); }))
          stay_.push_back(o);
        else
          rest_.push_back(o);
      }
    }
    const int c = piece_cost_[static_cast<std::size_t>(p)];
    if (!rest_.empty()) {
      if (extra_src_.size() + rest_.size() * contexts_.size() > static_cast<std::size_t>(max_extra_ops_)) {
        fell_back_ = true;  // the piece pays whole, rest_ included
      } else {
        split_any_ = true;
        const int q = static_cast<int>(piece_cost_.size());
        piece_cost_.push_back(c);
        piece_listed_.push_back(1);
        piece_seen_.push_back(0);
        if (piece_ops_.size() <= static_cast<std::size_t>(q)) piece_ops_.resize(static_cast<std::size_t>(q) + 1);
        piece_ops_[static_cast<std::size_t>(q)] = rest_;
        for (int o : rest_) piece_[static_cast<std::size_t>(o)] = q;
        listed_ops(p) = stay_;
        for (int o : rest_) {
          // A copy is needed only where it could add something: o reached (a copy's
          // precondition includes o's, and unreachable facts stay so under any costs) and
          // some add not yet free (a free fact is never in the goal zone, so whatever adds
          // it cannot be in a cut or lower anything).
          if (!reached_[static_cast<std::size_t>(o)] ||
              std::all_of(adds(o).begin(), adds(o).end(), [&](int e) { return h_[static_cast<std::size_t>(e)] == 0; }))
            continue;
          for (int k : contexts_) add_copy(o, k, p);
        }
      }
    }
    piece_cost_[static_cast<std::size_t>(p)] = c - m;
    for (int o : ops_of_piece(p)) {
      cost_[static_cast<std::size_t>(o)] = c - m;
      if (reached_[static_cast<std::size_t>(o)]) lowered_.push_back(o);
    }
  }

  // Adds to piece p the operator o restricted to where k fires: precondition pre(o) ∪ pre(k),
  // o's adds, with its h^max bookkeeping from the current fact costs.
  void add_copy(int o, int k, int p) {
    merged_.clear();
    const auto po = pre(o);
    const auto pk = pre(k);
    std::set_union(po.begin(), po.end(), pk.begin(), pk.end(), std::back_inserter(merged_));
    if (merged_.size() > 1) std::erase(merged_, rt_.true_fact);
    const int id = base_ops_ + static_cast<int>(extra_src_.size());
    extra_src_.push_back(source(o));
    extra_pre_pool_.insert(extra_pre_pool_.end(), merged_.begin(), merged_.end());
    extra_pre_start_.push_back(static_cast<int>(extra_pre_pool_.size()));
    auto note = [&](int f) {
      if (fact_has_extra_[static_cast<std::size_t>(f)]) return;
      fact_has_extra_[static_cast<std::size_t>(f)] = 1;
      facts_with_extra_.push_back(f);
    };
    int best = merged_.front(), value = -1;
    for (int f : merged_) {
      extra_pre_of_[static_cast<std::size_t>(f)].push_back(id);
      note(f);
      if (h_[static_cast<std::size_t>(f)] > value) {
        value = h_[static_cast<std::size_t>(f)];
        best = f;
      }
    }
    // On a tie the copy is justified by its context's critical fact: the context is what the
    // cut paid for, and A* expands fewer nodes so than with the first maximal fact
    // (docs/planner.md). The fact must be in the merged precondition (true_fact may have been
    // left out of it): an edge is walked from a precondition only.
    const int context_fact = pcf_[static_cast<std::size_t>(k)];
    if (h_[static_cast<std::size_t>(context_fact)] == value && std::binary_search(merged_.begin(), merged_.end(), context_fact))
      best = context_fact;
    for (int e : adds(o)) {
      extra_achievers_[static_cast<std::size_t>(e)].push_back(id);
      note(e);
    }
    cost_.push_back(piece_cost_[static_cast<std::size_t>(p)]);
    piece_.push_back(p);
    in_cut_.push_back(0);
    // unreachable facts stay unreachable under any costs, so neither is a copy that needs one
    reached_.push_back(value != kInf);
    pcf_.push_back(best);
    maxpre_.push_back(value);
    piece_ops_[static_cast<std::size_t>(p)].push_back(id);
  }

  // Facts from which the goal is reached over zero-cost justification-graph edges.
  template <bool kExtra>
  void mark_goal_zone() {
    std::fill(in_zone_.begin(), in_zone_.end(), false);
    stack_.clear();
    stack_.push(rt_.goal_fact);
    in_zone_[static_cast<std::size_t>(rt_.goal_fact)] = true;
    while (!stack_.empty()) {
      const int f = stack_.pop();
      for (int pass = 0; pass < (kExtra ? 2 : 1); ++pass) {
        for (int o : achievers(f, pass)) {
          if (!reached_[static_cast<std::size_t>(o)] || cost_[static_cast<std::size_t>(o)] != 0) continue;
          const int p = pcf_[static_cast<std::size_t>(o)];
          if (!in_zone_[static_cast<std::size_t>(p)]) {
            in_zone_[static_cast<std::size_t>(p)] = true;
            stack_.push(p);
          }
        }
      }
    }
  }

  // Forward from the state over justification edges without entering the goal zone;
  // the ops that cross into it form the cut. Returns the cut's minimum cost.
  template <bool kExtra>
  int find_cut(const std::uint64_t* s) {
    std::fill(in_v0_.begin(), in_v0_.end(), false);
    for (int o : cut_) in_cut_[static_cast<std::size_t>(o)] = false;
    cut_.clear();
    stack_.clear();
    auto visit = [&](int f) {
      if (!in_v0_[static_cast<std::size_t>(f)] && !in_zone_[static_cast<std::size_t>(f)]) {
        in_v0_[static_cast<std::size_t>(f)] = true;
        stack_.push(f);
      }
    };
    rt_.for_each_true(s, t_.num_facts(), visit);
    int m = kInf;
    while (!stack_.empty()) {
      const int f = stack_.pop();
      for (int pass = 0; pass < (kExtra ? 2 : 1); ++pass) {
        for (int o : ops_with_pre(f, pass)) {
          if (!reached_[static_cast<std::size_t>(o)] || pcf_[static_cast<std::size_t>(o)] != f) continue;
          bool crosses = false;
          for (int e : adds<kExtra>(o)) {
            if (in_zone_[static_cast<std::size_t>(e)]) crosses = true;
            else visit(e);
          }
          if (crosses && !in_cut_[static_cast<std::size_t>(o)]) {
            in_cut_[static_cast<std::size_t>(o)] = true;
            cut_.push_back(o);
            m = std::min(m, cost_[static_cast<std::size_t>(o)]);
          }
        }
      }
    }
    return m == kInf ? 0 : m;
  }

  // Costs only went down, so h^max only goes down: propagate decreases from the cut.
  template <bool kExtra>
  void lower_hmax(const std::vector<int>& cheaper) {
    stack_.clear();
    auto offer = [&](int o) {
      const int v = maxpre_[static_cast<std::size_t>(o)] + cost_[static_cast<std::size_t>(o)];
      for (int e : adds<kExtra>(o)) {
        if (v < h_[static_cast<std::size_t>(e)]) {
          h_[static_cast<std::size_t>(e)] = v;
          stack_.push(e);
        }
      }
    };
    for (int o : cheaper) offer(o);
    while (!stack_.empty()) {
      const int f = stack_.pop();
      for (int pass = 0; pass < (kExtra ? 2 : 1); ++pass) {
        for (int o : ops_with_pre(f, pass)) {
          if (!reached_[static_cast<std::size_t>(o)]) continue;
          // Only lowering an op's maximal precondition can lower its max: h(pcf(o)) == maxpre(o)
          // holds for every reached op (a lowered pcf is on the stack and recomputes o when popped),
          // and lowering any other precondition leaves the max where it is.
          if (pcf_[static_cast<std::size_t>(o)] != f) continue;
          int best = -1, value = -1;
          for (int p : pre<kExtra>(o)) {
            if (h_[static_cast<std::size_t>(p)] > value) {
              value = h_[static_cast<std::size_t>(p)];
              best = p;
            }
          }
          if (value == maxpre_[static_cast<std::size_t>(o)] && best != pcf_[static_cast<std::size_t>(o)] &&
              h_[static_cast<std::size_t>(pcf_[static_cast<std::size_t>(o)])] == value)
            best = pcf_[static_cast<std::size_t>(o)];  // keep the old choice on ties: fewer changes
          pcf_[static_cast<std::size_t>(o)] = best;
          if (value < maxpre_[static_cast<std::size_t>(o)]) {
            maxpre_[static_cast<std::size_t>(o)] = value;
            offer(o);
          }
        }
      }
    }
  }

  const int base_ops_;    // the relaxed task's operators; the copies splits add follow them
  const int num_owners_;  // actions, the goal operator and axioms: the pieces an evaluation starts with
  const bool both_;       // BestOfBoth: a PerAction loop after the split one
  const bool split_;      // context splitting on a task with conditional effects
  std::vector<int> cost_;  // per operator: its piece's cost, lowered by the cuts so far
  std::vector<int> h_;
  std::vector<int> maxpre_;
  std::vector<int> pcf_;
  std::vector<char> reached_;
  std::vector<char> in_zone_;
  std::vector<char> in_v0_;
  std::vector<char> in_cut_;
  FactStack stack_;
  std::vector<int> cut_;
  std::vector<int> lowered_;       // reached operators whose cost the last cut lowered
  std::vector<char> owner_seen_;   // per action, while a cut is charged (PerAction)

  // Context splitting, reset by every evaluation. A piece is a set of operators sharing one
  // cost; piece p < num_owners_ starts as action p's operators.
  std::vector<int> owner_of_op_;
  std::vector<int> owner_cost_;
  std::vector<int> piece_;                    // per operator
  std::vector<int> piece_cost_;               // per piece
  std::vector<std::vector<int>> piece_ops_;   // per piece, where piece_listed_ (else the action's)
  std::vector<char> piece_listed_;
  std::vector<int> listed_pieces_;            // actions whose list an evaluation changed
  std::vector<char> piece_seen_;
  std::vector<int> cut_pieces_;
  std::vector<int> extra_src_;                // per copy: the task operator whose adds it has
  std::vector<int> extra_pre_pool_;           // the copies' preconditions, one after the other
  std::vector<int> extra_pre_start_;
  std::vector<std::vector<int>> extra_pre_of_;     // fact -> copies having it as precondition
  std::vector<std::vector<int>> extra_achievers_;  // fact -> copies adding it
  std::vector<char> fact_has_extra_;
  std::vector<int> facts_with_extra_;
  std::vector<int> contexts_, stay_, rest_, merged_;
  int max_extra_ops_ = 0;
  bool fell_back_ = false;  // a piece was charged whole this evaluation
  bool split_any_ = false;  // a piece was split this evaluation
};

}  // namespace

std::unique_ptr<Heuristic> make_lmcut(const GroundTask& task, LmCutConditionalEffects charging) {
  return std::make_unique<LmCutHeuristic>(task, charging, -1);
}

std::unique_ptr<Heuristic> make_lmcut(const GroundTask& task, LmCutConditionalEffects charging, int max_copies) {
  if (max_copies < 0) throw std::invalid_argument("max_copies must not be negative");
  return std::make_unique<LmCutHeuristic>(task, charging, max_copies);
}

}  // namespace octamp::planning::detail
