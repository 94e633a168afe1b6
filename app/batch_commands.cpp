// run, compare, merge, timing, plot: the experiments of paper Sec. IV as batches of `solve`s
// (experiments/batch runs them), and the paper's figures and tables drawn from their folders.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <tuple>

#include "app/commands.hpp"
#include "app/seed_option.hpp"
#include "core/execution/keyings.hpp"
#include "core/installation/build_version.hpp"
#include "core/installation/data_location.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "experiments/batch/batch_execution.hpp"
#include "experiments/batch/batch_folder.hpp"
#include "experiments/batch/batch_summary.hpp"
#include "experiments/batch/batch_tables.hpp"
#include "experiments/batch/comparison.hpp"
#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/durable_file.hpp"
#include "experiments/batch/figure_plotter.hpp"
#include "experiments/batch/run_settings.hpp"
#include "experiments/batch/sequence_sets.hpp"
#include "experiments/batch/shard_merge.hpp"
#include "experiments/batch/timing_tables.hpp"

namespace octamp::app {

namespace {

namespace fs = std::filesystem;
using namespace octamp::experiments;
using Clock = std::chrono::steady_clock;

struct RunOptions {
  std::string task;
  int runs = 10;
  int problems = 50;
  std::string seed = "1";
  std::string mode = "ac";
  std::string loop = "octamp";
  int jobs = 0;
  std::string out;
  bool resume = false;
  int max_replans = 3;
  int snapshots = 0;
  std::string shard;              ///< "I/N", empty: the whole batch
  std::vector<std::string> sets;  ///< key=value
  std::string scenario;           ///< a scenario file instead of the task's own
  bool report = false;            ///< `octamp report` of the folder at the end
};

struct CompareOptions {
  std::string task;
  std::string scenario;  ///< a scenario file instead of the task's own
  std::string modes = "sa,ac";
  std::string loop = "octamp";  ///< octamp, paper or both
  int runs = 1;
  int problems = 30;
  std::string seed = "1";
  int jobs = 0;
  std::string out;
  bool resume = false;
  int max_replans = 3;
  std::vector<std::string> sets;  ///< KEY=VALUE experiment parameters, every keying alike
  bool report = false;            ///< `octamp report` of the folder at the end
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t start = 0;;) {
    const std::size_t end = text.find(',', start);
    out.push_back(text.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

struct FigureOptions {
  std::vector<std::string> dirs;
  std::string out;
};

std::vector<Setting> settings_of(const std::vector<std::string>& texts, const char* command) {
  try {
    return parse_settings(texts);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("octamp ") + command + ": --set " + e.what());
  }
}

// A user's scenario file read before any folder is made: a bad file is bad input, and it names
// the task. Returns the task; `scenario` becomes the file's absolute path.
std::string task_of_scenario(std::string& scenario, const std::string& task, const char* command) {
  const auto spec = scenario::load_scenario(scenario, installation::data_dir());  // ScenarioError: bad input
  if (!task.empty() && task != spec.task)
    throw UsageError(std::string("octamp ") + command + ": --task " + task + " but " + scenario + " is a " + spec.task +
                     " scenario");
  scenario = fs::absolute(scenario).lexically_normal().string();
  return spec.task;
}

void print_tables(const fs::path& dir) {
  std::cout << "tables: " << (dir / "problems.csv").string() << ", " << (dir / "actions.csv").string() << ", "
            << (dir / "plans.csv").string() << ", " << (dir / "summary.json").string() << "\n";
}

// What `octamp run` configures: the batch, its folder, its shard.
BatchFolder run_batch_folder(RunOptions& o) {
  const std::uint64_t seed = seed_option(o.seed, "run");
  if (!o.scenario.empty()) o.task = task_of_scenario(o.scenario, o.task, "run");  // ScenarioError: bad input
  if (o.task.empty()) throw UsageError("octamp run: --task or --scenario is required");
  BatchFolder b;
  b.config = {o.task, o.runs, o.problems, seed, o.mode, o.max_replans, installation::build_version(), {}, 0, 1, o.scenario};
  std::vector<std::string> texts = loop_setting_texts(o.loop);
  texts.insert(texts.end(), o.sets.begin(), o.sets.end());
  b.config.settings = settings_of(texts, "run");
  try {
    if (!o.shard.empty()) std::tie(b.config.shard, b.config.shards) = parse_shard(o.shard);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("octamp run: --shard ") + e.what());
  }
  if (b.config.shards > b.config.runs)
    throw UsageError("octamp run: --shard " + o.shard + ": " + std::to_string(b.config.runs) + " runs make at most " +
                     std::to_string(b.config.runs) + " shards");
  b.dir = o.out.empty() ? fs::path("results") / (o.task + "-" + o.mode) : fs::path(o.out);
  return b;
}

int run_batch(RunOptions& o, const execution::CustomKeying& keying) {
  BatchFolder b;
  try {
    b = run_batch_folder(o);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  const int jobs = o.jobs > 0 ? o.jobs : default_jobs();
  const auto start = Clock::now();
  if (const int code = execute_batches({b}, {jobs, o.resume, o.snapshots, "run", keying}); code != kSuccess) return code;
  try {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (b.config.shards > 1) {
      // a shard is no batch: its summary and figures come from `octamp merge` of all shards
      write_atomically((b.dir / "shard.json").string(), shard_json(elapsed, jobs));
      std::cout << "shard " << b.config.shard << "/" << b.config.shards << " of " << o.task << " (" << o.mode << "): runs "
                << runs_text(b.runs()) << " done in " << duration_text(elapsed) << "; join the " << b.config.shards
                << " shard folders with `octamp merge OUT DIR…`\n";
      return kSuccess;
    }
    const BatchSummary s = summarise_folder(b);
    write_atomically((b.dir / "summary.json").string(), summary_json(b.config, s, elapsed, jobs));
    std::cout << summary_text(b.config, s, elapsed, jobs) << "\n" << sequence_set_text(b.config.seed, b.config.runs) << "\n";
    print_tables(b.dir);
    draw_batch_figures({b}, b.dir);
    return o.report ? run_report(b.dir, {}) : kSuccess;
  } catch (const std::exception& e) {
    std::cerr << "octamp run: " << e.what() << "\n";
    return kOutputError;
  }
}

// Table III and the failure causes of the finished batches (in --modes order), written and printed.
void write_comparison(const CompareOptions& o, std::uint64_t seed, const std::vector<BatchFolder>& batches, const fs::path& out,
                      double elapsed, int jobs) {
  Comparison c;
  for (const auto& b : batches) {
    ComparedMode m{b.dir.filename().string(), summarise_folder(b), failed_actions(read_csv((b.dir / "actions.csv").string()))};
    write_atomically((b.dir / "summary.json").string(), summary_json(b.config, m.summary, elapsed, jobs));
    c.modes.push_back(std::move(m));
  }
  write_atomically((out / "table3.md").string(), table3_markdown(c));
  write_atomically((out / "table3.csv").string(), table3_csv(c));
  write_atomically((out / "causes.md").string(), causes_markdown(c));
  write_atomically((out / "causes.csv").string(), causes_csv(c));
  std::string names;
  for (const auto& m : c.modes) names += (names.empty() ? "" : " vs ") + mode_title(m.mode);
  std::cout << batches.front().config.task << ", " << names << " on the same "
            << (o.runs > 1 ? std::to_string(o.runs) + " sequences × " : std::string()) << o.problems << " problems (seed "
            << seed << "), " << duration_text(elapsed) << " on " << jobs << (jobs == 1 ? " core" : " cores") << "\n"
            << sequence_set_text(seed, o.runs) << "\n\n"
            << table3_markdown(c) << "\nfailure causes:\n\n" << causes_markdown(c) << "\n";
  std::cout << "tables: " << (out / "table3.md").string() << ", " << (out / "table3.csv").string() << ", "
            << (out / "causes.md").string() << ", " << (out / "causes.csv").string() << "\n";
  draw_batch_figures(batches, out);
}

// The batches of a comparison: each keying of --modes under each loop of --loop, one folder each.
std::vector<BatchFolder> comparison_batches(const CompareOptions& o, std::uint64_t seed, const fs::path& out, const CommandHooks& hooks) {
  const std::vector<std::string> modes = split_list(o.modes);
  const std::vector<std::string> choices = hooks.mode_choices();
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (std::find(choices.begin(), choices.end(), modes[i]) == choices.end())
      throw UsageError("octamp compare: --modes: unknown keying '" + modes[i] + "' (the built-in ones: " +
                       execution::builtin_keying_list() + ")");
    if (std::find(modes.begin(), modes.begin() + static_cast<std::ptrdiff_t>(i), modes[i]) != modes.begin() + static_cast<std::ptrdiff_t>(i))
      throw UsageError("octamp compare: --modes names '" + modes[i] + "' twice");
  }
  std::vector<std::string> loops = o.loop == "both" ? std::vector<std::string>{"paper", "octamp"} : std::vector<std::string>{o.loop};
  std::vector<BatchFolder> batches;
  for (const auto& loop : loops) {
    std::vector<std::string> texts = loop_setting_texts(loop);
    texts.insert(texts.end(), o.sets.begin(), o.sets.end());
    const std::vector<Setting> settings = settings_of(texts, "compare");
    for (const auto& mode : modes) {
      BatchFolder b;
      b.config = {o.task, o.runs, o.problems, seed, mode, o.max_replans, installation::build_version(), settings, 0, 1, o.scenario};
      // with both loops, the paper's beside octamp's: "sa-paper-loop" next to "sa"
      b.dir = out / (loops.size() > 1 && loop == "paper" ? mode + "-paper-loop" : mode);
      batches.push_back(b);
    }
  }
  return batches;
}

int compare_modes(CompareOptions& o, const CommandHooks& hooks) {
  const std::uint64_t seed = seed_option(o.seed, "compare");
  try {
    if (!o.scenario.empty()) o.task = task_of_scenario(o.scenario, o.task, "compare");
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  if (o.task.empty()) o.task = "pouring";
  const fs::path out = o.out.empty() ? fs::path("results") / ("compare-" + o.task) : fs::path(o.out);
  const std::vector<BatchFolder> batches = comparison_batches(o, seed, out, hooks);
  if (fs::exists(out) && !fs::is_directory(out)) throw UsageError("octamp compare: " + out.string() + " is a file, not a folder");
  if (fs::exists(out) && !o.resume && !fs::is_empty(out))
    throw UsageError("octamp compare: " + out.string() +
                     " is not empty: --resume continues a comparison there; choose another --out for a new one");
  const int jobs = o.jobs > 0 ? o.jobs : default_jobs();
  const auto start = Clock::now();
  if (const int code = execute_batches(batches, {jobs, o.resume, 0, "compare", hooks.keying}); code != kSuccess) return code;
  try {
    write_comparison(o, seed, batches, out, std::chrono::duration<double>(Clock::now() - start).count(), jobs);
  } catch (const std::exception& e) {
    std::cerr << "octamp compare: " << e.what() << "\n";
    return kOutputError;
  }
  return o.report ? run_report(out, {}) : kSuccess;
}

// A figure command's body: a table that does not parse is bad input, anything else that goes
// wrong while writing is an output error.
int run_figure_command(const char* command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError&) {
    throw;
  } catch (const CsvError& e) {
    std::cerr << "octamp " << command << ": " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "octamp " << command << ": " << e.what() << "\n";
    return kOutputError;
  }
}

std::vector<BatchFolder> finished_folders(const std::vector<std::string>& dirs, const char* command) {
  std::vector<BatchFolder> batches;
  for (const auto& d : dirs) {
    try {
      batches.push_back(read_finished_folder(d));
    } catch (const UsageError& e) {
      throw UsageError(std::string("octamp ") + command + ": " + e.what());
    }
  }
  return batches;
}

int draw_timing(const FigureOptions& o) {
  const auto batches = finished_folders(o.dirs, "timing");
  std::vector<PlanTiming> plans;
  std::vector<GroundingRow> grounding;
  for (const auto& b : batches) {
    const auto p = plan_timings(b.config.task, read_csv((b.dir / "plans.csv").string()));
    plans.insert(plans.end(), p.begin(), p.end());
    grounding.push_back(grounding_timings(b.config.task + " (" + b.config.mode + ")", read_csv((b.dir / "actions.csv").string())));
  }
  const fs::path out = o.out.empty() ? fs::path(o.dirs.front()) : fs::path(o.out);
  fs::create_directories(out);
  const std::string tables = "planning time per plan length (every planner call, replans included):\n\n" +
                             planning_table_markdown(plans) + "\ngrounding per executed action context:\n\n" +
                             grounding_table_markdown(grounding);
  write_atomically((out / "fig7_plans.csv").string(), plan_timings_csv(plans));
  write_atomically((out / "fig7_timing.md").string(), tables);
  std::cout << tables << "\n";
  const PlotResult r = draw_planning(out / "fig7_planning.png", out / "fig7_plans.csv");
  std::cout << (r.drawn ? "figure: " + (out / "fig7_planning.png").string() : r.message) << "\n";
  return kSuccess;
}

int redraw(const FigureOptions& o) {
  const auto batches = finished_folders(o.dirs, "plot");
  // per_problem.csv again from the table, so a folder merged or edited by hand is redrawn right
  for (const auto& b : batches) write_atomically((b.dir / "per_problem.csv").string(), per_problem_csv(summarise_folder(b)));
  const fs::path out = o.out.empty() ? fs::path(o.dirs.front()) : fs::path(o.out);
  fs::create_directories(out);
  draw_batch_figures(batches, out);
  return kSuccess;
}

std::string loop_help() {
  return "octamp (default): the loop with octamp's additions; paper: the paper's own loop (the settings\n"
         "loop.ask_when_struck=0 loop.avoid_refused=0 loop.redemonstrate_failed=0, recorded as such)";
}

std::string set_help(const char* where) {
  return std::string("KEY=VALUE: an experiment parameter ") + where + " (repeatable):\n" + setting_help();
}

void add_run_command(CLI::App& app, int& exit_code, const CommandHooks& hooks) {
  auto* cmd = app.add_subcommand("run",
                                 "Run the experiment batch of paper Sec. IV: runs of seeded random problems, each run\n"
                                 "from an empty schema database, spread over processes, resumable");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("--task", o->task, "stacking or pouring (or the task of --scenario)")->check(CLI::IsMember({"stacking", "pouring"}));
  cmd->add_option("--scenario", o->scenario,
                  "a scenario file of one's own instead of scenarios/<task>/scenario.yaml (a changed scene, "
                  "objects or tolerances); recorded in batch.json");
  cmd->add_option("--runs", o->runs, "independent runs (default 10)")->check(CLI::Range(1, 100000));
  cmd->add_option("--problems", o->problems, "problems per run, in order on one database (default 50)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "batch seed: every problem and every demonstration follows from it (default 1)");
  cmd->add_option("--mode", o->mode, mode_help() + "\n(default ac)")->check(CLI::IsMember(hooks.mode_choices()));
  cmd->add_option("--loop", o->loop, loop_help())->check(CLI::IsMember({"octamp", "paper"}));
  cmd->add_option("--jobs", o->jobs, "processes (default: the number of cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--out", o->out, "output folder (default results/<task>-<mode>)");
  cmd->add_flag("--resume", o->resume, "continue the batch in --out after a kill");
  cmd->add_option("--max-replans", o->max_replans, "replans allowed per problem (default 3)")->check(CLI::Range(0, 100));
  cmd->add_option("--snapshots", o->snapshots, "contact sheets (Fig. 5) of the first K problems of run 0, in DIR/snapshots")
      ->check(CLI::Range(0, 100000));
  cmd->add_flag("--report", o->report, "write DIR/report/index.html at the end (octamp report)");
  cmd->add_option("--shard", o->shard,
                  "I/N: only the runs r with r % N == I, into a folder of their own; `octamp merge` joins the N "
                  "shard folders into the batch (Slurm array jobs: scripts/slurm/)");
  cmd->add_option("--set", o->sets, set_help("for the whole batch, recorded in batch.json and summary.json"))
      ->take_all()
      ->allow_extra_args(false);
  cmd->callback([o, &exit_code, hooks] {
    // the hook keys only the batch that names it
    exit_code = run_batch(*o, hooks.keying_for(o->mode));
  });
}

void add_compare_command(CLI::App& app, int& exit_code, const CommandHooks& hooks) {
  auto* cmd = app.add_subcommand("compare",
                                 "Keyings against each other on the same seeded problems (paper Table III, SA against AC):\n"
                                 "demonstrations, failures, plans without failure, and the failures' causes");
  auto o = std::make_shared<CompareOptions>();
  cmd->add_option("--task", o->task, "pouring (default) or stacking")->check(CLI::IsMember({"stacking", "pouring"}));
  cmd->add_option("--scenario", o->scenario, "a scenario file of one's own instead of the task's own (scenarios/variants/…)");
  cmd->add_option("--modes", o->modes, "the keyings compared, comma-separated, one row each (default sa,ac): " +
                                           execution::builtin_keying_list() + (hooks.keying ? ", " + hooks.keying.name : std::string()));
  cmd->add_option("--loop", o->loop,
                  "octamp (default): the loop with octamp's additions; paper: the paper's own loop (no stored pick\n"
                  "rehearsed, no refused action planned around, failed motions replayed again); both: each keying under\n"
                  "both, the paper's as <mode>-paper-loop")
      ->check(CLI::IsMember({"octamp", "paper", "both"}));
  cmd->add_option("--problems", o->problems, "problems, in order on one database per mode (default 30)")->check(CLI::Range(1, 100000));
  cmd->add_option("--runs", o->runs,
                  "sequences (default 1): each mode runs sequence r on the problems of run r of `octamp run`,\n"
                  "from an empty database; Table III then also gives the spread over sequences")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--seed", o->seed, "batch seed (default 1): the problems of run 0 of `octamp run --seed`");
  cmd->add_option("--jobs", o->jobs, "processes (default: the number of cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--out", o->out, "output folder (default results/compare-<task>)");
  cmd->add_flag("--resume", o->resume, "continue the comparison in --out after a kill");
  cmd->add_option("--max-replans", o->max_replans, "replans allowed per problem (default 3)")->check(CLI::Range(0, 100));
  cmd->add_flag("--report", o->report, "write OUT/report/index.html at the end (octamp report)");
  cmd->add_option("--set", o->sets, set_help("for every keying, recorded in each batch.json"))->take_all()->allow_extra_args(false);
  cmd->callback([o, &exit_code, hooks] { exit_code = compare_modes(*o, hooks); });
}

void add_figure_commands(CLI::App& app, int& exit_code) {
  {
    auto* cmd = app.add_subcommand("merge", "Join the shard folders of one batch (octamp run --shard I/N) into its batch folder:\n"
                                            "the tables, summary and figures of the whole batch, as one machine makes them");
    auto o = std::make_shared<FigureOptions>();
    cmd->add_option("out", o->out, "the batch folder to write (new or empty)")->required();
    cmd->add_option("dirs", o->dirs, "the shard folders, all N of them, in any order")->required();
    cmd->callback([o, &exit_code] { exit_code = merge_shards(o->out, o->dirs); });
  }
  {
    auto* cmd = app.add_subcommand("timing",
                                   "Fig. 7 from batch folders: planning time against plan length for every plan, and\n"
                                   "the grounding timings per executed action context");
    auto o = std::make_shared<FigureOptions>();
    cmd->add_option("dirs", o->dirs, "batch folders (octamp run --out)")->required();
    cmd->add_option("--out", o->out, "where to write fig7_planning.png and the tables (default: the first folder)");
    cmd->callback([o, &exit_code] { exit_code = run_figure_command("timing", [&] { return draw_timing(*o); }); });
  }
  {
    auto* cmd = app.add_subcommand("plot", "Redraw Figs. 3 and 4 of batch folders without rerunning anything; several\n"
                                           "folders (e.g. stacking and pouring) share one figure");
    auto o = std::make_shared<FigureOptions>();
    cmd->add_option("dirs", o->dirs, "batch folders (octamp run --out)")->required();
    cmd->add_option("--out", o->out, "where to write the figures (default: the first folder)");
    cmd->callback([o, &exit_code] { exit_code = run_figure_command("plot", [&] { return redraw(*o); }); });
  }
}

}  // namespace

void add_batch_commands(CLI::App& app, int& exit_code, const CommandHooks& hooks) {
  add_run_command(app, exit_code, hooks);
  add_compare_command(app, exit_code, hooks);
  add_figure_commands(app, exit_code);
}

}  // namespace octamp::app
