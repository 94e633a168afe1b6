#include "experiments/batch/batch_report.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiments/batch/csv_table.hpp"

namespace octamp::experiments {

namespace fs = std::filesystem;

std::vector<FailedProblem> failed_problems(const fs::path& batch_dir) {
  const CsvTable actions = read_csv((batch_dir / "actions.csv").string());
  const CsvTable problems = read_csv((batch_dir / "problems.csv").string());
  std::map<std::pair<int, int>, FailedProblem> found;
  const std::size_t run = actions.column("run"), problem = actions.column("problem"), plan = actions.column("plan"),
                    step = actions.column("step"), action = actions.column("action"), outcome = actions.column("outcome"),
                    cause = actions.column("cause");
  std::map<std::pair<int, int>, std::vector<RecordedAction>> recorded;
  for (std::size_t i = 0; i < actions.rows.size(); ++i) {
    const int r = static_cast<int>(actions.integer(i, run)), k = static_cast<int>(actions.integer(i, problem));
    const int pl = static_cast<int>(actions.integer(i, plan)), st = static_cast<int>(actions.integer(i, step));
    recorded[{r, k}].emplace_back(pl, st, actions.rows[i][action], actions.rows[i][outcome], actions.rows[i][cause]);
    if (actions.rows[i][outcome] == "ok") continue;
    FailedProblem& f = found[{r, k}];
    f.run = r;
    f.problem = k;
    f.failures.push_back({pl, st, actions.rows[i][action], actions.rows[i][cause]});
  }
  for (auto& [where, f] : found) f.recorded = std::move(recorded[where]);
  const std::size_t prun = problems.column("run"), pproblem = problems.column("problem"), pseed = problems.column("seed");
  for (std::size_t i = 0; i < problems.rows.size(); ++i) {
    const auto it = found.find({static_cast<int>(problems.integer(i, prun)), static_cast<int>(problems.integer(i, pproblem))});
    if (it != found.end()) {
      try {
        it->second.seed = std::stoull(problems.rows[i][pseed]);
      } catch (const std::exception&) {
        throw CsvError(problems.file + ":" + std::to_string(problems.lines[i]) + ": seed '" + problems.rows[i][pseed] + "' is no seed");
      }
    }
  }
  std::vector<FailedProblem> out;
  for (auto& [where, f] : found) out.push_back(std::move(f));
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

std::string anchor(const std::string& batch, int run, int problem) {
  return "failure-" + batch + "-" + std::to_string(run) + "-" + std::to_string(problem);
}

std::string table_of(const CsvTable& t, const std::string& id, const std::vector<std::string>& columns) {
  std::vector<std::size_t> shown;
  for (const auto& c : columns)
    if (const auto i = t.find_column(c)) shown.push_back(*i);
  std::string out = "<table id=\"" + id + "\" class=\"sortable\"><thead><tr>";
  for (const std::size_t c : shown) out += "<th>" + html_escape(t.header[c]) + "</th>";
  out += "</tr></thead><tbody>\n";
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (const std::size_t c : shown) out += "<td>" + html_escape(row[c]) + "</td>";
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

std::string summary_rows(const std::vector<ReportBatch>& batches) {
  std::string out =
      "<table id=\"summary\"><thead><tr><th>batch</th><th>task</th><th>runs × problems</th><th>solved</th><th>plans without "
      "failure</th><th>failures</th><th>diverged</th><th>demonstrations</th><th>replans</th><th>simulated s</th><th>wall "
      "s</th></tr></thead><tbody>\n";
  for (const auto& b : batches) {
    const fs::path file = b.dir / "summary.json";
    std::ifstream in(file);
    if (!in) continue;
    nlohmann::json j;
    try {
      in >> j;
    } catch (const nlohmann::json::exception& e) {
      throw CsvError(file.string() + ": not JSON: " + e.what());
    }
    const auto& t = j.at("totals");
    const auto& c = j.at("config");
    auto number = [](const nlohmann::json& v, int decimals) {
      std::ostringstream s;
      s.setf(std::ios::fixed);
      s.precision(decimals);
      s << v.get<double>();
      return s.str();
    };
    out += "<tr><td>" + html_escape(b.label) + "</td><td>" + html_escape(c.value("task", "")) + "</td><td>" +
           std::to_string(c.value("runs", 0)) + " × " + std::to_string(c.value("problems", 0)) + "</td><td>" +
           std::to_string(t.value("solved", 0)) + "</td><td>" + std::to_string(t.value("without_failure", 0)) + " / " +
           std::to_string(t.value("problems", 0)) + "</td><td>" + std::to_string(t.value("failures", 0)) + "</td><td>" +
           std::to_string(t.value("diverged", 0)) + "</td><td>" + std::to_string(t.value("demonstrations", 0)) + "</td><td>" +
           std::to_string(t.value("replans", 0)) + "</td><td>" + number(t.value("sim_seconds", nlohmann::json(0.0)), 1) +
           "</td><td>" + number(j.value("elapsed_seconds", nlohmann::json(0.0)), 1) + "</td></tr>\n";
  }
  return out + "</tbody></table>\n";
}

// the problems of one batch, with a link to each failure's section
std::string problems_table(const ReportBatch& b, const std::vector<ReportedFailure>& failures) {
  const CsvTable t = read_csv((b.dir / "problems.csv").string());
  std::string out = "<table id=\"problems-" + html_escape(b.label) +
                    "\" class=\"sortable problems\"><thead><tr><th>run</th><th>problem</th><th>seed</th><th>plan length</th>"
                    "<th>actions</th><th>demonstrations</th><th>failures</th><th>replans</th><th>solved</th><th>sim s</th>"
                    "<th>wall s</th><th>end</th></tr></thead><tbody>\n";
  const std::vector<std::string> columns{"run", "problem", "seed", "plan_length", "actions", "demonstrations", "failures",
                                         "replans", "solved", "sim_s", "wall_s", "end"};
  std::vector<std::size_t> at;
  for (const auto& c : columns) at.push_back(t.column(c));
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const int run = static_cast<int>(t.integer(i, at[0])), problem = static_cast<int>(t.integer(i, at[1]));
    bool shown = false;
    for (const auto& f : failures) shown = shown || (f.batch == b.label && f.problem.run == run && f.problem.problem == problem);
    out += t.integer(i, at[6]) > 0 ? "<tr class=\"failed\">" : "<tr>";
    for (std::size_t c = 0; c < at.size(); ++c) {
      const std::string cell = html_escape(t.rows[i][at[c]]);
      if (c == 6 && shown) out += "<td><a href=\"#" + anchor(b.label, run, problem) + "\">" + cell + "</a></td>";
      else out += "<td>" + cell + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

std::string failure_section(const ReportedFailure& f) {
  const auto& p = f.problem;
  std::string out = "<section class=\"failure\" id=\"" + anchor(f.batch, p.run, p.problem) + "\">\n<h3>" + html_escape(f.batch) +
                    ", run " + std::to_string(p.run) + ", problem " + std::to_string(p.problem) + " (seed " +
                    std::to_string(p.seed) + ")</h3>\n";
  if (!f.note.empty()) out += "<p class=\"note\">" + html_escape(f.note) + "</p>\n";
  if (!f.contact_sheet.empty())
    out += "<figure><img src=\"" + html_escape(f.contact_sheet) + "\" alt=\"contact sheet of every action\" class=\"sheet\">" +
           "<figcaption>every action of the problem, as it ended</figcaption></figure>\n";
  for (std::size_t i = 0; i < p.failures.size(); ++i) {
    const auto& a = p.failures[i];
    out += "<figure class=\"clip\">";
    const std::string poster = i < f.posters.size() ? f.posters[i] : "";
    if (i < f.videos.size() && !f.videos[i].empty())
      out += "<video controls muted preload=\"metadata\" src=\"" + html_escape(f.videos[i]) + "\"" +
             (poster.empty() ? "" : " poster=\"" + html_escape(poster) + "\"") + "></video>";
    else if (!poster.empty())
      out += "<img class=\"frame\" src=\"" + html_escape(poster) + "\" alt=\"the failed action as it ended\">";
    out += "<figcaption><b>plan " + std::to_string(a.plan) + ", step " + std::to_string(a.step) + ": " + html_escape(a.action) +
           "</b><br>" + html_escape(a.cause) + "</figcaption></figure>\n";
  }
  return out + "</section>\n";
}

constexpr const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:1.5em;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:.5em 0 1.5em;font-size:13px}
th,td{border:1px solid #ccc;padding:3px 7px;text-align:left}
th{background:#eee}
table.sortable th{cursor:pointer}
tr.failed td{background:#fde8e8}
figure{display:inline-block;margin:.4em 1em .8em 0;vertical-align:top}
img.sheet{max-width:100%}
video,img.frame{width:480px;max-width:100%;display:block}
figure.clip figcaption{max-width:480px;font-size:13px}
.note{color:#555;font-size:13px}
.figures img{max-width:640px;width:45%;margin-right:1em}
</style>
)";

// sorts a table by the clicked column, numbers as numbers
constexpr const char* kSort = R"(<script>
document.querySelectorAll('table.sortable th').forEach(function(th){th.addEventListener('click',function(){
var table=th.closest('table'),body=table.tBodies[0],i=Array.prototype.indexOf.call(th.parentNode.children,th);
var up=th.dataset.up!=='1';th.dataset.up=up?'1':'0';
var rows=Array.prototype.slice.call(body.rows);
rows.sort(function(a,b){var x=a.cells[i].textContent,y=b.cells[i].textContent,p=parseFloat(x),q=parseFloat(y);
var c=(!isNaN(p)&&!isNaN(q))?p-q:x.localeCompare(y);return up?c:-c;});
rows.forEach(function(r){body.appendChild(r);});});});
</script>
)";

}  // namespace

std::string report_html(const ReportPage& page) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html_escape(page.title) +
                    "</title>\n" + kStyle + "</head><body>\n<h1>" + html_escape(page.title) + "</h1>\n";
  out += "<h2>Summary</h2>\n" + summary_rows(page.batches);
  if (!page.table3_csv.empty() && fs::exists(page.table3_csv)) {
    out += "<h2>Table III</h2>\n";
    out += table_of(read_csv(page.table3_csv.string()), "table3",
                    {"mode", "source", "problems", "demonstrations", "failures", "without_failure", "percent_without_failure",
                     "solved", "sequences", "percent_mean_over_sequences", "percent_sd_over_sequences", "acs_stored"});
  }
  if (!page.figures.empty()) {
    out += "<h2>Figures</h2>\n<div class=\"figures\">";
    for (const auto& f : page.figures) out += "<img src=\"" + html_escape(f) + "\" alt=\"" + html_escape(f) + "\">";
    out += "</div>\n";
  }
  if (!page.causes_csv.empty() && fs::exists(page.causes_csv)) {
    const CsvTable causes = read_csv(page.causes_csv.string());
    out += "<h2>Failure causes</h2>\n" + table_of(causes, "causes", causes.header);
  }
  if (!page.disturbances_csv.empty() && fs::exists(page.disturbances_csv)) {
    const CsvTable d = read_csv(page.disturbances_csv.string());
    out += "<h2>Disturbances</h2>\n" + table_of(d, "disturbances", d.header);
  }
  out += "<h2>Problems</h2>\n<p>Click a column's head to sort; a failure count links to the failure.</p>\n";
  for (const auto& b : page.batches) out += "<h3>" + html_escape(b.label) + "</h3>\n" + problems_table(b, page.failures);
  out += "<h2>Failures</h2>\n";
  if (page.failures.empty()) out += "<p>No action failed.</p>\n";
  for (const auto& f : page.failures) out += failure_section(f);
  return out + kSort + "</body></html>\n";
}

}  // namespace octamp::experiments
