// plan, validate, states, examples: the planner side of the CLI (core only).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/installation/data_location.hpp"
#include "app/commands.hpp"
#include "app/seed_option.hpp"
#include "core/pddl/parser.hpp"
#include "core/pddl/pddl_error.hpp"
#include "core/planning/planner.hpp"
#include "core/statespace/initial_states.hpp"

namespace octamp::app {

namespace {

using planning::SearchStatus;

int exit_code_of(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved: return kSuccess;
    case SearchStatus::Unsolvable: return kNoPlan;
    case SearchStatus::LimitReached: return kLimitReached;
  }
  return kInternalError;
}

const char* lmcut_effects_name(planning::LmCutConditionalEffects e) {
  switch (e) {
    case planning::LmCutConditionalEffects::PerAction: return "per-action";
    case planning::LmCutConditionalEffects::ContextSplitting: return "context-splitting";
    case planning::LmCutConditionalEffects::BestOfBoth: return "best-of-both";
  }
  return "?";
}

std::string outcome_json(const planning::PlanningOutcome& o, const planning::SearchConfig& c) {
  nlohmann::ordered_json j;
  j["status"] = to_string(o.status);
  j["search"] = to_string(c.algorithm);
  j["heuristic"] = c.algorithm == planning::SearchAlgorithm::BreadthFirst ? "none" : to_string(o.heuristic);
  j["plan"] = nlohmann::ordered_json::array();
  for (const auto& a : o.plan) j["plan"].push_back(a.str());
  j["length"] = o.plan.size();
  j["cost"] = o.cost;
  j["unit_cost"] = o.unit_cost;
  j["expanded"] = o.stats.expanded;
  j["generated"] = o.stats.generated;
  j["evaluated"] = o.stats.evaluated;
  j["initial_h"] = o.stats.initial_h;
  j["facts"] = o.num_facts;
  j["actions"] = o.num_actions;
  j["time_s"] = {{"parse", o.times.parse}, {"ground", o.times.ground}, {"search", o.times.search}, {"total", o.times.total()}};
  j["search_memory_bytes"] = o.peak_search_memory_bytes;
  if (c.algorithm != planning::SearchAlgorithm::BreadthFirst && o.heuristic == planning::HeuristicKind::LmCut)
    j["lmcut_effects"] = lmcut_effects_name(c.lmcut);
  if (!o.limit_hit.empty()) j["limit"] = o.limit_hit;
  return j.dump() + "\n";
}


/// Options shared by plan and examples.
struct SearchOptions {
  std::string search = "astar";
  std::string heuristic;  // default depends on the search
  // signed: CLI11 reads "-5" into an unsigned option as 2^64 - 5
  std::int64_t max_expansions = 0;
  double time_limit = 0.0;
  double max_memory_mb = 0.0;
  std::string lmcut_effects;  // "" = not given: per-action

  void add_to(CLI::App* cmd) {
    cmd->add_option("--search", search, "astar (optimal, default), gbfs (greedy best-first, satisficing) or bfs (breadth-first, optimal for unit cost)")
        ->check(CLI::IsMember({"astar", "gbfs", "bfs"}));
    cmd->add_option("--heuristic", heuristic,
                    "auto (default for astar: hmax up to 100 ground actions, lmcut above), hmax, lmcut, "
                    "ff (default for gbfs) or blind")
        ->check(CLI::IsMember({"auto", "lmcut", "hmax", "ff", "blind"}));
    cmd->add_option("--lmcut-effects", lmcut_effects,
                    "how LM-cut charges cuts of actions with conditional effects: per-action (default), "
                    "context-splitting or best-of-both (docs/planner.md)");
    cmd->add_option("--max-expansions", max_expansions, "stop with 'limit reached' after N expansions (0: no limit)");
    cmd->add_option("--time-limit", time_limit, "stop with 'limit reached' after S seconds of search (0: no limit)");
    // checked in config(), not by a CLI11 validator: those cost every process start ~10k instructions
    cmd->add_option("--max-memory", max_memory_mb,
                    "stop with 'limit reached' when the search's state tables exceed M MiB (0: no limit)");
  }
  [[nodiscard]] planning::SearchConfig config() const {
    planning::SearchConfig c;
    c.algorithm = planning::algorithm_from_string(search);
    c.heuristic = heuristic.empty() ? (c.algorithm == planning::SearchAlgorithm::Gbfs ? planning::HeuristicKind::FF
                                                                                       : planning::HeuristicKind::Auto)
                                    : planning::heuristic_from_string(heuristic);
    // NaN, infinities and negative numbers would otherwise mean "no limit" (or, cast to an
    // integer, undefined behaviour) without a word
    if (max_expansions < 0) throw UsageError("octamp: --max-expansions takes a non-negative whole number");
    if (lmcut_effects.empty() || lmcut_effects == "per-action") c.lmcut = planning::LmCutConditionalEffects::PerAction;
    else if (lmcut_effects == "context-splitting") c.lmcut = planning::LmCutConditionalEffects::ContextSplitting;
    else if (lmcut_effects == "best-of-both") c.lmcut = planning::LmCutConditionalEffects::BestOfBoth;
    else throw UsageError("octamp: --lmcut-effects takes per-action, context-splitting or best-of-both, got '" + lmcut_effects + "'");
    if (!(std::isfinite(time_limit) && time_limit >= 0 && time_limit <= 1e7))
      throw UsageError("octamp: --time-limit takes a number of seconds in [0, 1e7]");
    if (!(std::isfinite(max_memory_mb) && max_memory_mb >= 0 && max_memory_mb <= 1e9))
      throw UsageError("octamp: --max-memory takes a non-negative number of MiB (at most 1e9)");
    if (max_expansions > 0) c.limits.max_expansions = static_cast<std::uint64_t>(max_expansions);
    if (time_limit > 0) c.limits.max_seconds = time_limit;
    if (max_memory_mb > 0) c.limits.max_memory_bytes = static_cast<std::uint64_t>(max_memory_mb * 1024.0 * 1024.0);
    return c;
  }
};

/// Combinations the options accept but whose result is not what the names suggest.
void warn_about(const planning::SearchConfig& c, const SearchOptions& o) {
  if (c.algorithm == planning::SearchAlgorithm::AStar && c.heuristic == planning::HeuristicKind::FF)
    std::cerr << "octamp: note: h^FF is inadmissible, so A* with it is not guaranteed to find an optimal plan "
                 "(use hmax or lmcut for optimal plans)\n";
  if (c.algorithm == planning::SearchAlgorithm::BreadthFirst && !o.heuristic.empty())
    std::cerr << "octamp: note: breadth-first search uses no heuristic; --heuristic " << o.heuristic << " is ignored\n";
}

void print_outcome(std::ostream& out, const planning::PlanningOutcome& o, bool json, const planning::SearchConfig& c) {
  if (json) {
    out << outcome_json(o, c);
  } else if (o.status == SearchStatus::Solved) {
    out << planning::format_plan(o.plan, o.cost, o.unit_cost);
  }
}

/// On stderr, so that a plan on stdout stays what validators read; the exit code is the
/// planning outcome's, as for a file that declares its requirements.
void print_warnings(const std::vector<pddl::PddlWarning>& warnings) {
  for (const auto& w : warnings) std::cerr << w.str() << "\n";
}

/// The warnings the reader gave before the error, then the error itself.
void print_error(const pddl::PddlError& e) {
  for (const auto& w : e.earlier_warnings()) std::cerr << w << "\n";
  std::cerr << e.what() << "\n";
}

void report_status(const planning::PlanningOutcome& o, const std::string& problem) {
  if (o.status == SearchStatus::Unsolvable) std::cerr << "octamp: no plan exists for " << problem << " (proved unsolvable)\n";
  if (o.status == SearchStatus::LimitReached)
    std::cerr << "octamp: search limit reached (" << o.limit_hit << ") for " << problem << " before a plan was found\n";
}

}  // namespace

void add_planning_commands(CLI::App& app, int& exit_code) {
  // plan
  {
    auto* cmd = app.add_subcommand("plan", "Plan a PDDL problem and print the plan (VAL / Fast Downward format)");
    auto domain = std::make_shared<std::string>();
    auto problem = std::make_shared<std::string>();
    auto output = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    auto opts = std::make_shared<SearchOptions>();
    cmd->add_option("--domain,-d", *domain, "PDDL domain file")->required();
    cmd->add_option("--problem,-p", *problem, "PDDL problem file")->required();
    cmd->add_option("-o,--output", *output, "write the plan (or the JSON) to FILE instead of standard output");
    cmd->add_flag("--json", *json, "print a JSON object: status, plan, length, expanded nodes, time per phase");
    opts->add_to(cmd);
    cmd->callback([=, &exit_code] {
      try {
        const auto config = opts->config();
        warn_about(config, *opts);
        const auto o = planning::plan_texts(pddl::read_text_file(*domain), *domain, pddl::read_text_file(*problem),
                                            *problem, config);
        print_warnings(o.warnings);
        // `auto` picks h^max on small tasks: only now is it known whether LM-cut ran
        if (!opts->lmcut_effects.empty() &&
            (config.algorithm == planning::SearchAlgorithm::BreadthFirst || o.heuristic != planning::HeuristicKind::LmCut))
          std::cerr << "octamp: note: --lmcut-effects only changes LM-cut, and this search used "
                    << (config.algorithm == planning::SearchAlgorithm::BreadthFirst ? std::string("no heuristic")
                                                                                     : to_string(o.heuristic))
                    << "\n";
        report_status(o, *problem);
        if (output->empty()) {
          print_outcome(std::cout, o, *json, config);
        } else {
          std::ofstream f(*output);
          if (!f) {
            std::cerr << "octamp: cannot write " << *output << "\n";
            exit_code = kBadInput;
            return;
          }
          print_outcome(f, o, *json, config);
        }
        exit_code = exit_code_of(o.status);
      } catch (const pddl::PddlError& e) {
        print_error(e);
        exit_code = kBadInput;
      } catch (const std::invalid_argument& e) {
        std::cerr << "octamp: " << e.what() << "\n";
        exit_code = kBadInput;
      }
    });
  }
  // validate
  {
    auto* cmd = app.add_subcommand("validate", "Check a plan file against a domain and problem (exit 0 when valid)");
    auto domain = std::make_shared<std::string>();
    auto problem = std::make_shared<std::string>();
    auto plan = std::make_shared<std::string>();
    cmd->add_option("--domain,-d", *domain, "PDDL domain file")->required();
    cmd->add_option("--problem,-p", *problem, "PDDL problem file")->required();
    cmd->add_option("--plan", *plan, "plan file, one (action arg ...) per line")->required();
    cmd->callback([=, &exit_code] {
      try {
        const auto d = pddl::load_domain(*domain);
        print_warnings(d.warnings);
        const auto p = pddl::load_problem(*problem, d);
        print_warnings(p.warnings);
        const auto steps = planning::parse_plan(pddl::read_text_file(*plan), *plan);
        const auto v = planning::validate_plan(d, p, steps);
        std::cout << (v.valid ? "valid: " : "invalid: ") << v.message;
        if (v.valid) std::cout << ", cost " << v.cost;
        std::cout << "\n";
        exit_code = v.valid ? kSuccess : kBadInput;
      } catch (const pddl::PddlError& e) {
        print_error(e);
        exit_code = kBadInput;
      }
    });
  }
  // examples: the current main job
  {
    auto* cmd = app.add_subcommand("examples", "Plan the paper's Table II stacking and pouring problems and print the plans");
    auto opts = std::make_shared<SearchOptions>();
    opts->add_to(cmd);
    cmd->callback([=, &exit_code] {
      exit_code = kSuccess;
      for (const std::string task : {"stacking", "pouring"}) {
        const std::string dir = installation::data_dir().string() + "/scenarios/" + task;
        try {
          const auto config = opts->config();
          const auto o = planning::plan_texts(pddl::read_text_file(dir + "/domain.pddl"), dir + "/domain.pddl",
                                              pddl::read_text_file(dir + "/problems/table2.pddl"),
                                              dir + "/problems/table2.pddl", config);
          print_warnings(o.warnings);
          std::cout << "; " << task << " (paper Table II initial state): " << to_string(o.status) << ", "
                    << o.plan.size() << " steps, " << o.stats.expanded << " expanded, "
                    << std::fixed << std::setprecision(3) << o.times.total() * 1e3 << " ms\n"
                    << std::defaultfloat;
          print_outcome(std::cout, o, false, config);
          report_status(o, dir + "/problems/table2.pddl");
          if (o.status != SearchStatus::Solved) exit_code = exit_code_of(o.status);
        } catch (const pddl::PddlError& e) {
          print_error(e);
          exit_code = kBadInput;
        } catch (const std::invalid_argument& e) {
          std::cerr << "octamp: " << e.what() << "\n";
          exit_code = kBadInput;
          return;
        }
      }
    });
  }
}

}  // namespace octamp::app
