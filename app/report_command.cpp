// report: one static HTML page for a batch or comparison folder, with a replay of every problem
// that had a failure (its contact sheet and a video of each failed action), rendered in parallel.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "experiments/batch/batch_execution.hpp"
#include "experiments/batch/batch_config.hpp"
#include "experiments/batch/batch_folder.hpp"
#include "experiments/batch/batch_report.hpp"
#include "experiments/batch/csv_table.hpp"
#include "experiments/batch/durable_file.hpp"
#include "experiments/batch/exit_status.hpp"
#include "experiments/batch/failure_replay.hpp"
#include "experiments/batch/figure_plotter.hpp"
#include "experiments/batch/process_pool.hpp"
#include "experiments/batch/timing_tables.hpp"
#include "sim/render/render_error.hpp"

namespace octamp::app {

namespace fs = std::filesystem;
using namespace octamp::experiments;

namespace {

// A finished batch with its whole configuration (settings, seed, scenario): a replay runs it.
BatchFolder full_batch(const fs::path& dir) {
  BatchFolder b = read_finished_folder(dir.string());
  b.config = read_batch_json(read_text_file((dir / "batch.json").string()), (dir / "batch.json").string());
  return b;
}

// The batches a folder holds: itself, or its subfolders that are batch folders (compare, disturb).
std::vector<BatchFolder> batches_in(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw UsageError("octamp report: " + dir.string() + " is no folder");
  if (fs::exists(dir / "batch.json")) return {full_batch(dir)};
  std::vector<fs::path> subs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / "batch.json")) subs.push_back(e.path());
  std::sort(subs.begin(), subs.end());
  // Table III's order: SA before AC
  std::stable_sort(subs.begin(), subs.end(), [](const fs::path& a, const fs::path& b) {
    return a.filename() == "sa" && b.filename() != "sa";
  });
  if (subs.empty())
    throw UsageError("octamp report: " + dir.string() + " is neither a batch folder nor a comparison folder (no batch.json in it or its subfolders)");
  std::vector<BatchFolder> out;
  for (const auto& s : subs) out.push_back(full_batch(s));
  return out;
}

// A small file's text without its line end, or `otherwise` when it is missing.
std::string text_or(const fs::path& file, const std::string& otherwise) {
  if (!fs::exists(file)) return otherwise;
  std::string text = read_text_file(file.string());
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

int write_report(const fs::path& dir, const ReportOptions& o) {
  const std::vector<BatchFolder> batches = batches_in(dir);
  const fs::path out = o.out.empty() ? dir / "report" : fs::path(o.out);
  fs::create_directories(out / "failures");
  const auto relative = [&](const fs::path& p) { return fs::relative(p, out).generic_string(); };

  ReportPage page;
  page.title = "octamp " + batches.front().config.task + ": " + dir.filename().string();
  for (const auto& b : batches) page.batches.push_back({fs::exists(dir / "batch.json") ? b.config.mode : b.dir.filename().string(), b.dir});
  for (const char* f : {"fig3_acs.png", "fig4_demo_ratio.png", "fig_disturbances.png"})
    if (fs::exists(dir / f)) page.figures.push_back(relative(dir / f));
  // Fig. 7 from the batches' plans tables, drawn beside the page
  std::vector<PlanTiming> plans;
  for (const auto& b : batches) {
    const auto p = plan_timings(b.config.task, read_csv((b.dir / "plans.csv").string()));
    plans.insert(plans.end(), p.begin(), p.end());
  }
  write_atomically((out / "fig7_plans.csv").string(), plan_timings_csv(plans));
  if (draw_planning(out / "fig7_planning.png", out / "fig7_plans.csv").drawn) page.figures.push_back("fig7_planning.png");
  if (fs::exists(dir / "table3.csv")) page.table3_csv = dir / "table3.csv";
  if (fs::exists(dir / "causes.csv")) page.causes_csv = dir / "causes.csv";
  if (fs::exists(dir / "disturbances.csv")) page.disturbances_csv = dir / "disturbances.csv";

  // every failed problem replayed in a process of its own
  struct Unit {
    std::size_t batch;
    FailedProblem problem;
    fs::path folder;
  };
  std::vector<Unit> units;
  for (std::size_t i = 0; i < batches.size(); ++i)
    for (auto& p : failed_problems(batches[i].dir)) {
      const fs::path folder = out / "failures" / (page.batches[i].label + "_run" + std::to_string(p.run) + "_problem" + std::to_string(p.problem));
      units.push_back({i, std::move(p), folder});
    }
  std::cout << "octamp report: replaying " << units.size() << " problem" << (units.size() == 1 ? "" : "s") << " with a failure on "
            << o.jobs << (o.jobs == 1 ? " process" : " processes") << "\n";
  const ReplayMedia media{o.width, o.height, o.fps, o.videos};
  const std::vector<int> codes = run_in_processes(
      static_cast<int>(units.size()), o.jobs,
      [&](int u) {
        const Unit& unit = units[static_cast<std::size_t>(u)];
        fs::create_directories(unit.folder);
        fs::remove(unit.folder / "error.txt");
        try {
          (void)replay_failed_problem(batches[unit.batch], unit.problem, unit.folder, media);
          return 0;
        } catch (const std::exception& e) {
          std::ofstream(unit.folder / "error.txt") << e.what() << "\n";
          std::cerr << "octamp report: " << page.batches[unit.batch].label << " run " << unit.problem.run << " problem "
                    << unit.problem.problem << ": the replay stopped: " << e.what() << "\n";
          return 1;
        }
      },
      {});
  for (std::size_t u = 0; u < units.size(); ++u) {
    const Unit& unit = units[u];
    ReportedFailure f;
    f.batch = page.batches[unit.batch].label;
    f.problem = unit.problem;
    const fs::path json = unit.folder / "replay.json";
    if (codes[u] == 0 && fs::exists(json)) {
      const auto j = nlohmann::json::parse(text_or(json, "{}"));
      f.replayed = true;
      f.reproduced = j.value("reproduced", false);
      if (const std::string sheet = j.value("contact_sheet", std::string()); !sheet.empty()) f.contact_sheet = relative(unit.folder / sheet);
      for (const auto& v : j.value("videos", std::vector<std::string>())) f.videos.push_back(v.empty() ? "" : relative(unit.folder / v));
      for (const auto& v : j.value("posters", std::vector<std::string>())) f.posters.push_back(v.empty() ? "" : relative(unit.folder / v));
      f.note = "Replayed from " + j.value("database", std::string()) + ". " +
               (f.reproduced ? std::string("The replay ran as the batch did.")
                             : "The replay did not run as the batch did (" + j.value("difference", std::string()) +
                                   "): what is shown is the replay.");
    } else {
      f.note = "No replay: " + text_or(unit.folder / "error.txt", "its process ended with code " + std::to_string(codes[u]));
    }
    page.failures.push_back(std::move(f));
  }
  write_atomically((out / "index.html").string(), report_html(page));
  int unreproduced = 0;
  for (const auto& f : page.failures) unreproduced += f.replayed && f.reproduced ? 0 : 1;
  std::cout << "octamp report: " << (out / "index.html").string() << " (" << page.failures.size() << " failed problem"
            << (page.failures.size() == 1 ? "" : "s") << (unreproduced ? ", " + std::to_string(unreproduced) + " not replayed as in the batch" : "")
            << ")\n";
  return kSuccess;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("report", "A static HTML page for a batch or comparison folder: summary, Table III, figures,\n"
                                           "the problems, and a contact sheet and videos of every problem with a failure");
  auto dir = std::make_shared<std::string>();
  auto o = std::make_shared<ReportOptions>();
  cmd->add_option("dir", *dir, "the batch or comparison folder (octamp run / compare / disturb --out)")->required();
  cmd->add_option("--out", o->out, "the page's folder (default DIR/report)");
  cmd->add_option("--jobs", o->jobs, "processes for the replays (default: the number of cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--width", o->width, "video width in pixels (default 480)")->check(CLI::Range(64, 1920));
  cmd->add_option("--height", o->height, "video height in pixels (default 360)")->check(CLI::Range(48, 1080));
  cmd->add_option("--fps", o->fps, "video frames per simulated second (default 12)")->check(CLI::Range(1.0, 120.0));
  cmd->add_flag("--no-videos", [o](std::int64_t) { o->videos = false; }, "contact sheets only");
  cmd->callback([dir, o, &exit_code] { exit_code = run_report(*dir, *o); });
}

int run_report(const fs::path& dir, ReportOptions o) {
  if (o.jobs <= 0) o.jobs = default_jobs();
  const auto said = [](const std::exception& e, int code) {
    std::cerr << "octamp report: " << e.what() << "\n";
    return code;
  };
  try {
    return write_report(dir, o);
  } catch (const UsageError&) {
    throw;
  } catch (const CsvError& e) {
    return said(e, kBadInput);
  } catch (const nlohmann::json::exception& e) {
    return said(e, kBadInput);
  } catch (const std::invalid_argument& e) {  // a batch.json this octamp did not write
    return said(e, kBadInput);
  } catch (const sim::RenderError& e) {
    return said(e, kOutputError);
  } catch (const FileError& e) {
    return said(e, kOutputError);
  } catch (const fs::filesystem_error& e) {
    return said(e, kOutputError);
  } catch (...) {
    return report_sim_command_error("report", std::current_exception());
  }
}

}  // namespace octamp::app
