#pragma once
// The batch figures drawn by matplotlib (scripts/plot_figures.py) from the CSV tables octamp
// wrote. A machine without a Python that has matplotlib gets a clear message and no figure;
// the batch's tables are complete either way.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace octamp::experiments {

struct BatchFolder;

/// Whether a figure was drawn; `message` says why not.
struct PlotResult {
  bool drawn = false;
  std::string message;
};

/// fig3_acs.png and fig4_demo_ratio.png in `outdir`, one curve per (label, per_problem.csv).
PlotResult draw_curves(const std::filesystem::path& outdir,
                       const std::vector<std::pair<std::string, std::filesystem::path>>& series);

/// Figs. 3 and 4 of `batches` into `outdir`, one curve per batch; prints where they are or why
/// not (the tables are complete either way).
void draw_batch_figures(const std::vector<BatchFolder>& batches, const std::filesystem::path& outdir);

/// Fig. 7: planning time against plan length, from fig7_plans.csv.
PlotResult draw_planning(const std::filesystem::path& png, const std::filesystem::path& plans_csv);

/// The disturbance experiment: plans without failure and problems solved against the slide's
/// size, one curve per mode and handling, from disturbances.csv.
PlotResult draw_disturbances(const std::filesystem::path& png, const std::filesystem::path& table_csv);

}  // namespace octamp::experiments
