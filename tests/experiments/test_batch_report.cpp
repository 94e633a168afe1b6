// The report page written from a batch's tables: escaping, the problems with failures found in
// actions.csv, a failure's media and notes, and the tables the page must hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "experiments/batch/batch_report.hpp"
#include "experiments/batch/csv_table.hpp"
#include "tests/scratch_path.hpp"

namespace octamp::experiments {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// a batch folder of two problems: run 0 problem 1 had two failed actions
fs::path small_batch(const std::string& name) {
  const fs::path dir = test::scratch_path(name);
  write(dir / "problems.csv",
        "run,problem,seed,plan_length,actions,demonstrations,failures,replans,solved,sim_s,wall_s,end\n"
        "0,0,11,2,2,2,0,0,1,9.5,1.2,goal reached\n"
        "0,1,18446744073709551615,2,4,1,2,2,1,30.1,3.4,goal reached\n");
  write(dir / "actions.csv",
        "run,problem,plan,step,action,key,demonstrated,outcome,cause\n"
        "0,0,0,0,pick-top whiteb tablel,k,1,ok,\n"
        "0,0,0,1,place-top whiteb blueb,k,1,ok,\n"
        "0,1,0,0,pick-top whiteb tablel,k,0,failed,\"stored motion: the robot struck <blueb> & more\"\n"
        "0,1,1,0,pick-top whiteb tablel,k,0,failed,lifted nothing\n"
        "0,1,2,0,pick-top whiteb tablel,k,1,ok,\n"
        "0,1,2,1,place-top whiteb blueb,k,1,ok,\n");
  write(dir / "summary.json",
        R"({"config": {"task": "stacking", "runs": 1, "problems": 2}, "totals": {"problems": 2, "solved": 2, "without_failure": 1,)"
        R"( "failures": 2, "diverged": 0, "demonstrations": 3, "replans": 2, "sim_seconds": 39.6}, "elapsed_seconds": 4.6})");
  return dir;
}

TEST(BatchReport, HtmlEscapingCoversMarkupCharacters) {
  EXPECT_EQ(html_escape("a <b> & \"c\""), "a &lt;b&gt; &amp; &quot;c&quot;");
  EXPECT_EQ(html_escape("plain"), "plain");
}

TEST(BatchReport, TheProblemsWithFailuresAreFoundWithTheirFailedStepsAndSeeds) {
  const auto failed = failed_problems(small_batch("batch"));
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0].run, 0);
  EXPECT_EQ(failed[0].problem, 1);
  EXPECT_EQ(failed[0].seed, 18446744073709551615ULL);  // seeds use all 64 bits
  ASSERT_EQ(failed[0].failures.size(), 2u);
  EXPECT_EQ(failed[0].failures[1].plan, 1);
  EXPECT_EQ(failed[0].failures[1].cause, "lifted nothing");
}

TEST(BatchReport, ThePageHoldsTheTablesTheFailureAndItsMedia) {
  const fs::path dir = small_batch("page");
  ReportPage page;
  page.title = "stacking <test>";
  page.batches = {{"ac", dir}};
  page.figures = {"../fig3_acs.png"};
  ReportedFailure f;
  f.batch = "ac";
  f.problem = failed_problems(dir).at(0);
  f.contact_sheet = "failures/ac_run0_problem1/contact_sheet.png";
  f.videos = {"failures/ac_run0_problem1/failure_0.mp4", ""};
  f.posters = {"failures/ac_run0_problem1/failure_0.png", "failures/ac_run0_problem1/failure_1.png"};
  f.replayed = f.reproduced = true;
  f.note = "Replayed from the batch's checkpoint.";
  page.failures = {f};
  const std::string html = report_html(page);
  EXPECT_NE(html.find("<title>stacking &lt;test&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<table id=\"summary\">"), std::string::npos);
  EXPECT_NE(html.find("<td>1 / 2</td>"), std::string::npos) << "plans without failure";
  EXPECT_NE(html.find("<table id=\"problems-ac\""), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"failed\">"), std::string::npos);
  EXPECT_NE(html.find("href=\"#failure-ac-0-1\""), std::string::npos) << "the failure count links to the section";
  EXPECT_NE(html.find("id=\"failure-ac-0-1\""), std::string::npos);
  EXPECT_NE(html.find("src=\"failures/ac_run0_problem1/failure_0.mp4\""), std::string::npos);
  EXPECT_NE(html.find("poster=\"failures/ac_run0_problem1/failure_0.png\""), std::string::npos);
  EXPECT_NE(html.find("<img class=\"frame\" src=\"failures/ac_run0_problem1/failure_1.png\""), std::string::npos)
      << "a clip without a video shows its last frame";
  EXPECT_NE(html.find("the robot struck &lt;blueb&gt; &amp; more"), std::string::npos) << "the cause, escaped";
  EXPECT_NE(html.find("lifted nothing"), std::string::npos) << "a failure without a video still shows its cause";
  EXPECT_NE(html.find("<img src=\"../fig3_acs.png\""), std::string::npos);
  EXPECT_EQ(html.find("<table id=\"table3\""), std::string::npos) << "a single batch has no Table III";
  EXPECT_EQ(html.find("<table id=\"disturbances\""), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos) << "no script from elsewhere";
}

TEST(BatchReport, ADisturbanceFoldersTableIsShown) {
  const fs::path dir = small_batch("disturbed");
  write(dir.parent_path() / "disturbances.csv", "mode,handling,kind,size_m,solved\nac,none,slide,0.04,43\n");
  ReportPage page;
  page.batches = {{"ac-none-0.04", dir}};
  page.disturbances_csv = dir.parent_path() / "disturbances.csv";
  const std::string html = report_html(page);
  EXPECT_NE(html.find("<table id=\"disturbances\""), std::string::npos);
  EXPECT_NE(html.find("<td>slide</td>"), std::string::npos);
  EXPECT_NE(html.find("<table id=\"problems-ac-none-0.04\""), std::string::npos);
}

TEST(BatchReport, ATableThatDoesNotParseIsAnErrorNamingTheFile) {
  const fs::path dir = small_batch("bad");
  write(dir / "problems.csv", "run,problem,seed\n0,1\n");
  ReportPage page;
  page.batches = {{"ac", dir}};
  try {
    (void)report_html(page);
    FAIL() << "no error";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("problems.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace octamp::experiments
