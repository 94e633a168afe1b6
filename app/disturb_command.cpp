// disturb: the disturbance experiment. One batch per key mode, way of meeting a disturbance
// (play on, adapt the running motion, replan, both) and slide size, all on the same problems,
// each problem's disturbance drawn from its seed; then the table of what each came to and a
// figure of success against the size of the slide.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "app/commands.hpp"
#include "app/seed_option.hpp"
#include "core/installation/build_version.hpp"
#include "experiments/batch/batch_execution.hpp"
#include "experiments/batch/batch_folder.hpp"
#include "experiments/batch/comparison.hpp"
#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/disturbance_tables.hpp"
#include "experiments/batch/durable_file.hpp"
#include "experiments/batch/figure_plotter.hpp"
#include "experiments/batch/run_settings.hpp"
#include "experiments/batch/sequence_sets.hpp"

namespace octamp::app {

namespace {

namespace fs = std::filesystem;
using namespace octamp::experiments;

struct DisturbOptions {
  std::string task = "stacking";
  std::string kind = "slide";
  std::string sizes = "0,0.02,0.04,0.06,0.08,0.10";
  std::string handlings = "none,adapt,replan,adapt+replan";
  std::string modes = "ac,sa";
  int runs = 1;
  int problems = 50;
  std::string seed = std::to_string(kHeldOutSeed);
  double probability = 1.0;
  double near = 0.2;
  int jobs = 0;
  std::string out;
  bool resume = false;
  int max_replans = 3;
  std::vector<std::string> sets;
};

std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<double> sizes_of(const std::string& text) {
  std::vector<double> out;
  for (const auto& s : comma_list(text)) {
    std::size_t used = 0;
    double v = -1.0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || !(v >= 0.0 && v <= 0.3))
      throw UsageError("octamp disturb: --sizes: '" + s + "' is no size in metres in [0, 0.3]");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError("octamp disturb: --sizes is empty");
  return out;
}

// "ac-adapt+replan-40mm", "ac-none-12.5mm": the folder of one batch (sizes are told apart to 0.1 mm)
std::string folder_name(const std::string& mode, const std::string& handling, double size) {
  const long tenths = std::lround(size * 10000.0);
  return mode + "-" + handling + "-" + std::to_string(tenths / 10) + (tenths % 10 ? "." + std::to_string(tenths % 10) : "") + "mm";
}

struct Cell {
  std::string mode;
  std::string handling;
  double size = 0.0;
  BatchFolder folder;
};

std::vector<Cell> plan_cells(const DisturbOptions& o, const fs::path& out) {
  const std::uint64_t seed = seed_option(o.seed, "disturb");
  std::vector<Setting> user;
  try {
    user = parse_settings(o.sets);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("octamp disturb: --set ") + e.what());
  }
  for (const auto& s : user)
    if (s.key == "player.follow_target" || s.key == "disturbance.probability" || s.key == "disturbance.size" ||
        s.key == "disturbance.near" || s.key == "disturbance.kind")
      throw UsageError("octamp disturb: --set " + s.key + " is what the experiment sets; use --handling, --sizes, --probability, --near or --kind");
  const std::vector<double> sizes = sizes_of(o.sizes);
  std::set<std::string> folders;
  std::vector<Cell> cells;
  for (const auto& mode : comma_list(o.modes)) {
    if (mode != "ac" && mode != "sa") throw UsageError("octamp disturb: --modes: '" + mode + "' is neither ac nor sa");
    for (const auto& name : comma_list(o.handlings)) {
      const DisturbanceHandling* h = nullptr;
      try {
        h = &disturbance_handling(name);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("octamp disturb: --handling: ") + e.what());
      }
      for (const double size : sizes) {
        std::vector<Setting> settings = user;
        settings.push_back({"player.follow_target", h->follow_target});
        // size 0 is the undisturbed batch every other size is measured against
        settings.push_back({"disturbance.probability", size > 0.0 ? o.probability : 0.0});
        settings.push_back({"disturbance.size", size});
        settings.push_back({"disturbance.kind", o.kind});
        settings.push_back({"disturbance.near", o.near});
        Cell c{mode, h->name, size, {}};
        c.folder.config = {o.task, o.runs, o.problems, seed, mode, h->replan ? o.max_replans : 0, installation::build_version(),
                           checked_settings(settings), 0, 1};
        c.folder.dir = out / folder_name(mode, h->name, size);
        if (!folders.insert(c.folder.dir.filename().string()).second)
          throw UsageError("octamp disturb: " + mode + ", " + h->name + " and " + std::to_string(size) +
                           " m are given twice (sizes are told apart to 0.1 mm)");
        cells.push_back(std::move(c));
      }
    }
  }
  if (cells.empty()) throw UsageError("octamp disturb: no mode or no handling given");
  return cells;
}

int disturb(const DisturbOptions& o) {
  const fs::path out = o.out.empty() ? fs::path("results") / ("disturb-" + o.task) : fs::path(o.out);
  if (fs::exists(out) && !fs::is_directory(out)) throw UsageError("octamp disturb: " + out.string() + " is a file, not a folder");
  if (fs::exists(out) && !o.resume && !fs::is_empty(out))
    throw UsageError("octamp disturb: " + out.string() +
                     " is not empty: --resume continues the experiment there; choose another --out for a new one");
  const std::vector<Cell> cells = plan_cells(o, out);
  std::vector<BatchFolder> batches;
  for (const auto& c : cells) batches.push_back(c.folder);
  const int jobs = o.jobs > 0 ? o.jobs : default_jobs();
  const auto start = std::chrono::steady_clock::now();
  if (const int code = execute_batches(batches, {jobs, o.resume, 0, "disturb", {}}); code != kSuccess) return code;
  try {
    std::vector<DisturbanceCell> table;
    for (const auto& c : cells) {
      table.push_back(disturbance_cell(c.mode, c.handling, c.size,
                                       read_problem_rows(read_csv((c.folder.dir / "problems.csv").string(), true)),
                                       failed_actions(read_csv((c.folder.dir / "actions.csv").string()))));
      table.back().kind = o.kind;
    }
    set_extra_time(table);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_atomically((out / "disturbances.csv").string(), disturbance_csv(table));
    write_atomically((out / "disturbances.md").string(), disturbance_markdown(table));
    write_atomically((out / "disturbance_causes.csv").string(), disturbance_causes_csv(table));
    const std::uint64_t seed = cells.front().folder.config.seed;
    std::cout << o.task << (o.kind == "knock" ? ", objects' tops knocked" : ", objects slid along the table")
              << " as the hand comes within " << o.near << " m (probability "
              << o.probability << "), " << o.runs << " × " << o.problems << " problems (seed " << seed << ") per batch, "
              << duration_text(elapsed) << " on " << jobs << (jobs == 1 ? " core" : " cores") << "\n"
              << sequence_set_text(seed, o.runs) << "\n\n"
              << disturbance_markdown(table) << "\ntables: " << (out / "disturbances.md").string() << ", "
              << (out / "disturbances.csv").string() << ", " << (out / "disturbance_causes.csv").string() << "\n";
    const PlotResult r = draw_disturbances(out / "fig_disturbances.png", out / "disturbances.csv");
    std::cout << (r.drawn ? "figure: " + (out / "fig_disturbances.png").string() : r.message) << "\n";
    return kSuccess;
  } catch (const CsvError& e) {
    std::cerr << "octamp disturb: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "octamp disturb: " << e.what() << "\n";
    return kOutputError;
  }
}

}  // namespace

void add_disturb_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "disturb",
      "The disturbance experiment: objects slid along the table (or their tops knocked) as a stored motion's\n"
      "hand comes near them, one batch per key mode, handling and size on the same problems; the table of\n"
      "problems solved, plans without failure, failures by cause, replans and extra simulated time, and\n"
      "success against the size");
  auto o = std::make_shared<DisturbOptions>();
  cmd->add_option("--task", o->task, "stacking (default) or pouring")->check(CLI::IsMember({"stacking", "pouring"}));
  cmd->add_option("--kind", o->kind, "slide (default: the object slid along the table) or knock (its top led and let go)")
      ->check(CLI::IsMember({"slide", "knock"}));
  cmd->add_option("--sizes", o->sizes,
                  "how far, in metres, comma separated (default 0,0.02,0.04,0.06,0.08,0.10; 0: undisturbed)");
  cmd->add_option("--handling", o->handlings,
                  "comma separated (default none,adapt,replan,adapt+replan): none (the motion plays as it started, no\n"
                  "replan), adapt (the running\n"
                  "motion follows its target, paper Fig. 9), replan (a failure is replanned from), adapt+replan;\n"
                  "also segment and segment+replan (octamp's default: each segment starts from the target's pose then)");
  cmd->add_option("--modes", o->modes, "key modes, comma separated (default ac,sa)");
  cmd->add_option("--runs", o->runs, "sequences per batch (default 1)")->check(CLI::Range(1, 10000));
  cmd->add_option("--problems", o->problems, "problems per sequence (default 50)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "batch seed (default " + std::to_string(kHeldOutSeed) + ", the held-out sequences)");
  cmd->add_option("--probability", o->probability, "that a problem is disturbed (default 1)")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--near", o->near, "hand distance at which the object is disturbed, m (default 0.2)")->check(CLI::Range(0.01, 1.0));
  cmd->add_option("--max-replans", o->max_replans, "replans the replanning handlings allow (default 3)")->check(CLI::Range(0, 100));
  cmd->add_option("--jobs", o->jobs, "processes (default: the number of cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--out", o->out, "output folder (default results/disturb-<task>)");
  cmd->add_flag("--resume", o->resume, "continue the experiment in --out after a kill");
  cmd->add_option("--set", o->sets, "KEY=VALUE: another experiment parameter for every batch (repeatable; octamp run --help lists them)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->callback([o, &exit_code] { exit_code = disturb(*o); });
}

}  // namespace octamp::app
