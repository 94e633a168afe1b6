// End to end: the octamp process plans, writes VAL-style plans and JSON, and its exit code
// tells "plan found", "no plan exists", "limit reached" and "bad input" apart.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "tests/process_runner.hpp"
#include "tests/scratch_path.hpp"

namespace {

using octamp::test::ProcessResult;

ProcessResult run(const std::string& args) { return octamp::test::run_octamp(args); }

const std::string kSrc = OCTAMP_SOURCE_DIR;
const std::string kStacking = "--domain " + kSrc + "/scenarios/stacking/domain.pddl --problem " + kSrc +
                              "/scenarios/stacking/problems/table2.pddl";

}  // namespace

TEST(CliPlan, PrintsAValidPlanInValFormat) {
  const ProcessResult r = run("plan " + kStacking);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("(pick-top whiteb blueb)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; cost = 12 (unit cost)"), std::string::npos) << r.out;
}

TEST(CliPlan, WritesPlanFileThatValidates) {
  const std::string plan = octamp::test::scratch_path("stacking.plan").string();
  ASSERT_EQ(run("plan " + kStacking + " -o " + plan).code, 0);
  const ProcessResult v = run("validate " + kStacking + " --plan " + plan);
  EXPECT_EQ(v.code, 0) << v.out;
  EXPECT_NE(v.out.find("valid: plan valid"), std::string::npos);
}

TEST(CliPlan, JsonHasPlanLengthExpansionsAndPhaseTimes) {
  const ProcessResult r = run("plan --json " + kStacking);
  EXPECT_EQ(r.code, 0) << r.out;
  for (const char* key : {"\"status\":\"solved\"", "\"length\":12", "\"expanded\":", "\"parse\":", "\"ground\":",
                          "\"search\":"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
}

TEST(CliPlan, ExitCodesSeparateNoPlanLimitAndBadInput) {
  const std::string bw = kSrc + "/tests/core/data/blocksworld-domain.pddl";
  EXPECT_EQ(run("plan --domain " + bw + " --problem " + kSrc + "/tests/core/data/blocksworld-unsolvable.pddl").code, 12);
  EXPECT_EQ(run("plan --search bfs --max-expansions 2 --domain " + bw + " --problem " + kSrc +
                   "/tests/core/data/blocksworld-4.pddl")
                .code,
            23);
  const std::string broken = octamp::test::scratch_path("broken.pddl").string();
  std::ofstream(broken) << "(define (problem b) (:domain stacking)\n (:objects whiteb - box)\n (:init (on whiteb redb))\n (:goal (on whiteb air)))\n";
  const ProcessResult bad = run("plan --domain " + kSrc + "/scenarios/stacking/domain.pddl --problem " + broken);
  EXPECT_EQ(bad.code, 31);
  EXPECT_NE(bad.out.find(broken + ":3:"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("unknown object 'redb'"), std::string::npos) << bad.out;
  EXPECT_EQ(run("plan --domain /nonexistent.pddl --problem x").code, 31);
  EXPECT_EQ(run("plan --bogus-flag").code, 2);
}

TEST(CliPlan, HelpDescribesOptions) {
  const ProcessResult r = run("plan --help");
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"--domain", "--problem", "--search", "--json", "--output", "--heuristic", "--max-expansions"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(CliPlan, WarnsThatAStarWithFFIsNotOptimalAndThatBfsIgnoresHeuristics) {
  const ProcessResult a = run("plan --search astar --heuristic ff " + kStacking);
  EXPECT_EQ(a.code, 0) << a.out;
  EXPECT_NE(a.out.find("not guaranteed to find an optimal plan"), std::string::npos) << a.out;
  const ProcessResult b = run("plan --search bfs --heuristic lmcut " + kStacking);
  EXPECT_EQ(b.code, 0) << b.out;
  EXPECT_NE(b.out.find("--heuristic lmcut is ignored"), std::string::npos) << b.out;
  const ProcessResult c = run("plan " + kStacking);
  EXPECT_EQ(c.out.find("note:"), std::string::npos) << c.out;  // the default is quiet
}

TEST(CliPlan, ActionCostsArePrintedAsGeneralCostAndValidated) {
  const std::string dir = kSrc + "/tests/core/data/pddl_features/action-cost-functions";
  const std::string task = "--domain " + dir + "/domain.pddl --problem " + dir + "/problem.pddl";
  const std::string plan = octamp::test::scratch_path("costs.plan").string();
  const ProcessResult r = run("plan " + task + " -o " + plan);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(plan);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "(drive a b)\n(drive b d)\n; cost = 10 (general cost)\n");
  const ProcessResult v = run("validate " + task + " --plan " + plan);
  EXPECT_EQ(v.code, 0) << v.out;
  EXPECT_NE(v.out.find("valid: plan valid, cost 10"), std::string::npos) << v.out;
  const ProcessResult j = run("plan --json " + task);
  EXPECT_NE(j.out.find("\"cost\":10,\"unit_cost\":false"), std::string::npos) << j.out;
}

TEST(CliPlan, MemoryLimitEndsTheSearchWithTheLimitExitCode) {
  const std::string bw = kSrc + "/tests/core/data/blocksworld-domain.pddl";
  const std::string prob = octamp::test::scratch_path("bw-rev9.pddl").string();
  {
    const ProcessResult r = run("plan --max-memory 0.5 --search bfs --domain " + bw + " --problem " + kSrc +
                                "/tests/core/data/blocksworld-4.pddl");
    EXPECT_EQ(r.code, 0) << r.out;  // small enough to finish under half a MiB
  }
  std::ofstream(prob) << "(define (problem rev) (:domain blocksworld) (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 - block)\n"
                         " (:init (handempty) (ontable b1) (on b2 b1) (on b3 b2) (on b4 b3) (on b5 b4) (on b6 b5) (on b7 b6)"
                         " (on b8 b7) (on b9 b8) (clear b9))\n"
                         " (:goal (and (ontable b9) (on b8 b9) (on b7 b8) (on b6 b7) (on b5 b6) (on b4 b5) (on b3 b4) (on b2 b3) (on b1 b2))))\n";
  const ProcessResult r = run("plan --max-memory 1 --search bfs --domain " + bw + " --problem " + prob);
  EXPECT_EQ(r.code, 23) << r.out;
  EXPECT_NE(r.out.find("search limit reached (memory)"), std::string::npos) << r.out;
  const ProcessResult negative = run("plan --max-memory -1 --domain " + bw + " --problem " + prob);
  EXPECT_EQ(negative.code, 2) << "a bad option value is a usage error";
  EXPECT_NE(negative.out.find("--max-memory takes a non-negative number of MiB"), std::string::npos) << negative.out;
  // NaN, infinity and negative numbers are refused, not read as "no limit"
  for (const std::string bad : {"--max-memory nan", "--max-memory inf", "--time-limit nan", "--time-limit -1",
                                "--time-limit inf", "--max-expansions -5", "--max-expansions 1.5"}) {
    const ProcessResult refused = run("plan " + bad + " --domain " + bw + " --problem " + prob);
    EXPECT_EQ(refused.code, 2) << bad << ": " << refused.out;
  }
}

TEST(CliPlan, LmCutChargesConditionalEffectsTheWayItIsTold) {
  // the two-gadget task of Heuristics.ContextSplittingChargesAnActionOnlyWhereItsCutEffectFires,
  // where LM-cut at the initial state is 4 charged per action and 6 (= h*) with context splitting
  const std::string dir = kSrc + "/tests/core/data/lmcut-gadgets/";
  const std::string files = " --json --heuristic lmcut --domain " + dir + "domain.pddl --problem " + dir + "problem.pddl";
  for (const auto& [way, h] : std::vector<std::pair<std::string, int>>{
           {"", 4}, {"per-action", 4}, {"context-splitting", 6}, {"best-of-both", 6}}) {
    const ProcessResult r = run("plan" + (way.empty() ? std::string() : " --lmcut-effects " + way) + files);
    ASSERT_EQ(r.code, 0) << way << ": " << r.out;
    EXPECT_NE(r.out.find("\"initial_h\":" + std::to_string(h) + ","), std::string::npos) << way << ": " << r.out;
    EXPECT_NE(r.out.find("\"cost\":6,"), std::string::npos) << way << ": " << r.out;
    if (!way.empty()) {
      EXPECT_NE(r.out.find("\"lmcut_effects\":\"" + way + "\""), std::string::npos) << r.out;
    }
  }
  const ProcessResult bad = run("plan --lmcut-effects cheapest" + files);
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--lmcut-effects takes per-action, context-splitting or best-of-both, got 'cheapest'"),
            std::string::npos)
      << bad.out;
  // where LM-cut is not the heuristic, the option is named as ignored
  const ProcessResult ignored =
      run("plan --lmcut-effects context-splitting --heuristic hmax --domain " + dir + "domain.pddl --problem " + dir + "problem.pddl");
  EXPECT_EQ(ignored.code, 0) << ignored.out;
  EXPECT_NE(ignored.out.find("--lmcut-effects only changes LM-cut"), std::string::npos) << ignored.out;
}

TEST(CliPlan, AnUndeclaredRequirementIsAWarningOnStderrThatLeavesThePlanAndExitCodeAlone) {
  // Fast Downward reads such files, so octamp does; what to declare goes to stderr,
  // and stdout (the plan validators read) is the one the declaring domain gives
  const std::string declared = octamp::test::scratch_path("req-declared.pddl").string();
  const std::string undeclared = octamp::test::scratch_path("req-undeclared.pddl").string();
  const std::string problem = octamp::test::scratch_path("req-problem.pddl").string();
  const std::string body =
      " (:predicates (ready ?x) (launched))\n"
      " (:action launch :parameters () :precondition (forall (?x) (ready ?x)) :effect (launched))\n"
      " (:action prepare :parameters (?x) :effect (ready ?x)))\n";
  std::ofstream(declared) << "(define (domain d) (:requirements :strips :universal-preconditions)\n" << body;
  std::ofstream(undeclared) << "(define (domain d) (:requirements :strips)\n" << body;
  std::ofstream(problem) << "(define (problem pr) (:domain d) (:objects a b) (:init) (:goal (launched)))\n";
  // stdout and stderr apart: the inner redirection wins over the runner's 2>&1
  auto plan = [&](const std::string& domain, const std::string& err) {
    return octamp::test::run_command("( " + std::string(OCTAMP_BINARY) + " plan --domain " + domain + " --problem " +
                                     problem + " 2>" + err + " )");
  };
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string err_declared = octamp::test::scratch_path("req-declared.err").string();
  const std::string err_undeclared = octamp::test::scratch_path("req-undeclared.err").string();
  const ProcessResult as_declared = plan(declared, err_declared);
  const ProcessResult as_written = plan(undeclared, err_undeclared);
  ASSERT_EQ(as_declared.code, 0) << as_declared.out << read(err_declared);
  EXPECT_EQ(as_written.code, 0) << read(err_undeclared);
  EXPECT_EQ(as_written.out, as_declared.out);
  EXPECT_NE(as_written.out.find("(launch)\n"), std::string::npos) << as_written.out;
  EXPECT_EQ(read(err_declared), "");
  EXPECT_EQ(read(err_undeclared), undeclared +
                                      ":3:48: warning: 'forall' used in the precondition of 'launch' without declaring "
                                      ":universal-preconditions (accepted, as Fast Downward does)\n");
  // validate reads the same files and says the same on stderr; its verdict is unchanged
  const std::string plan_file = octamp::test::scratch_path("req.plan").string();
  std::ofstream(plan_file) << as_written.out;
  const ProcessResult v = run("validate --domain " + undeclared + " --problem " + problem + " --plan " + plan_file);
  EXPECT_EQ(v.code, 0) << v.out;
  EXPECT_NE(v.out.find("valid: plan valid"), std::string::npos) << v.out;
  EXPECT_NE(v.out.find("warning: 'forall' used in the precondition of 'launch'"), std::string::npos) << v.out;
  // --json stays on stdout alone
  const std::string err_json = octamp::test::scratch_path("req-json.err").string();
  const ProcessResult j = octamp::test::run_command("( " + std::string(OCTAMP_BINARY) + " plan --json --domain " + undeclared +
                                                    " --problem " + problem + " 2>" + err_json + " )");
  EXPECT_EQ(j.code, 0);
  EXPECT_EQ(j.out.find("warning"), std::string::npos) << j.out;
  EXPECT_NE(read(err_json).find("warning: 'forall'"), std::string::npos);
  // a problem with an error after that domain: the domain's warning is still shown, before
  // the error, and the exit code is bad input's
  const std::string broken = octamp::test::scratch_path("req-broken.pddl").string();
  std::ofstream(broken) << "(define (problem pr) (:domain d) (:objects a b)\n (:init (ready c)) (:goal (launched)))\n";
  const std::string err_broken = octamp::test::scratch_path("req-broken.err").string();
  const ProcessResult b = octamp::test::run_command("( " + std::string(OCTAMP_BINARY) + " plan --domain " + undeclared +
                                                    " --problem " + broken + " 2>" + err_broken + " )");
  EXPECT_EQ(b.code, 31) << read(err_broken);  // bad input
  const std::string said = read(err_broken);
  const auto warned = said.find(undeclared + ":3:48: warning: 'forall'");
  const auto failed = said.find(broken + ":2:");
  EXPECT_NE(warned, std::string::npos) << said;
  EXPECT_NE(failed, std::string::npos) << said;
  EXPECT_LT(warned, failed) << said;
}
