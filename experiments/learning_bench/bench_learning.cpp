// Grounding an action context, timed as in the paper (Sec. IV): query a schema from a database
// of 1000 schemata (paper ≈ 5.7 ms), traverse it (≈ 10 ms in their robot loop), and generate a
// whole trajectory with a DMP (≈ 10.6 ms) or an LDS (≈ 5.1 ms). Targets here: query < 100 µs,
// traversal < 5 µs, a 3 s trajectory at 500 Hz < 1 ms either way.
//
//   bench_learning [--db=/path/to/scratch.sqlite] [google-benchmark flags]

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "core/motion/primitive.hpp"
#include "core/schema/schema_builder.hpp"
#include "core/schema/schema_traversal.hpp"
#include "core/schema/symbolic_action.hpp"
#include "core/schemadb/schema_database.hpp"

namespace {

using namespace octamp;

constexpr double kDt = 0.002;        // 500 Hz
constexpr double kDuration = 3.0;    // s
constexpr int kSchemata = 1000;

std::string g_db_path;

// Minimum-jerk progress.
double min_jerk(double u) { return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u); }

// A 3 s pour-like demonstration at 500 Hz: curved path and a tilt out and back.
std::pair<std::vector<double>, std::vector<Pose>> shaped_demo() {
  std::vector<double> t;
  std::vector<Pose> p;
  const int n = static_cast<int>(kDuration / kDt) + 1;
  for (int i = 0; i < n; ++i) {
    const double time = kDuration * i / (n - 1);
    const double s = min_jerk(time / kDuration);
    const Eigen::Vector3d pos = Eigen::Vector3d(0.15, 0.0, 0.1) * (1 - s) + Eigen::Vector3d(0.0, 0.05, 0.14) * s +
                                Eigen::Vector3d(0, 0, 0.05 * std::sin(std::numbers::pi * s));
    const Eigen::Quaterniond q(Eigen::AngleAxisd(1.2 * std::sin(std::numbers::pi * s), Eigen::Vector3d::UnitX()));
    t.push_back(time);
    p.push_back(Pose::from(pos, q));
  }
  return {t, p};
}

std::pair<std::vector<double>, std::vector<Pose>> straight_demo(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  std::vector<double> t;
  std::vector<Pose> p;
  for (int i = 0; i <= 100; ++i) {
    const double s = min_jerk(i / 100.0);
    t.push_back(0.01 * i);
    p.push_back(Pose::from(from + (to - from) * s, Eigen::Quaterniond::Identity()));
  }
  return {t, p};
}

// A grounded schema like a learned pick-for-pour: three point-to-point segments and one shaped.
schema::Schema make_schema(const std::string& label) {
  std::vector<demonstration::Segment> segments(4);
  const auto a = straight_demo({0.5, 0, 0.2}, {0.19, 0, 0.1});
  const auto b = straight_demo({0.19, 0, 0.1}, {0.15, 0, 0.1});
  const auto c = shaped_demo();
  const auto d = straight_demo({0.0, 0.05, 0.14}, {0.0, 0.05, 0.4});
  segments[0].times = a.first, segments[0].poses = a.second;
  segments[1].times = b.first, segments[1].poses = b.second;
  segments[1].gripper_at_end = motion::GripperCommand::Close;
  segments[2].times = c.first, segments[2].poses = c.second;
  segments[3].times = d.first, segments[3].poses = d.second;
  const auto abstract = schema::make_abstract_schema(label, "bottle", {"holding(hand, bottle)"});
  return schema::ground_schema(abstract, segments);
}

std::vector<schema::ActionContextKey> bench_keys() {
  std::vector<schema::ActionContextKey> keys;
  for (int i = 0; i < kSchemata; ++i) {
    schema::ActionContextKey k;
    k.pre = schema::SymbolicAction::parse("place-top obj" + std::to_string(i % 37) + " tablem");
    k.now = schema::SymbolicAction::parse("pick-side bottle table" + std::to_string(i % 3));
    k.post = schema::SymbolicAction::parse("pour water bottle cup" + std::to_string(i));
    keys.push_back(k);
  }
  return keys;
}

// Builds the 1000-schema database once per process (outside the timed region).
const std::string& database_path() {
  static const std::string path = [] {
    std::string p = g_db_path.empty() ? (std::filesystem::temp_directory_path() /
                                         ("octamp_bench_learning_" + std::to_string(::getpid()) + ".sqlite"))
                                            .string()
                                      : g_db_path;
    std::filesystem::remove(p);
    schemadb::OpenOptions fast;
    fast.sync_to_disk = false;
    schemadb::SchemaDatabase db(p, fast);
    const auto keys = bench_keys();
    const schema::Schema prototype = make_schema("proto");
    for (int i = 0; i < kSchemata; ++i) {
      schema::Schema s = prototype;
      const std::string label = "m" + std::to_string(i);
      // relabel the tree so every stored schema is distinct, as learned ones are
      s.root.label = label;
      for (std::size_t j = 0; j < s.root.children.size(); ++j) {
        auto& leaf = s.root.children[j];
        leaf.label = label + "_s" + std::to_string(j + 1);
        leaf.releasers.clear();
        if (j > 0) leaf.releasers.push_back(s.root.children[j - 1].done_condition());
        leaf.post_conditions.front() = leaf.done_condition();
      }
      db.insert(keys[i], keys[i], s, schemadb::Provenance{"bench", "2026-12-12T00:00:00Z", 1904, 4.0});
    }
    return p;
  }();
  return path;
}

void BM_QuerySchema(benchmark::State& state) {
  const schemadb::SchemaDatabase db(database_path());
  const auto keys = bench_keys();
  std::size_t i = 0;
  for (auto _ : state) {
    auto found = db.find(keys[(i * 7919) % keys.size()]);
    if (!found) state.SkipWithError("key not found");
    benchmark::DoNotOptimize(found);
    ++i;
  }
  state.counters["schemata"] = static_cast<double>(db.size());
}
BENCHMARK(BM_QuerySchema)->Unit(benchmark::kMicrosecond);

void BM_QueryMissingKey(benchmark::State& state) {
  const schemadb::SchemaDatabase db(database_path());
  schema::ActionContextKey missing;
  missing.now = schema::SymbolicAction::parse("pick-top nothing here");
  for (auto _ : state) benchmark::DoNotOptimize(db.find(missing));
}
BENCHMARK(BM_QueryMissingKey)->Unit(benchmark::kMicrosecond);

void BM_Traverse(benchmark::State& state) {
  const schema::Schema s = make_schema("m");
  // worst case: every leaf but the last is done, so traversal checks them all
  schema::ConditionSet truths;
  const auto leaves = s.leaves();
  for (std::size_t j = 0; j + 1 < leaves.size(); ++j) truths.insert(leaves[j]->done_condition());
  for (auto _ : state) {
    const auto r = schema::traverse(s, truths);
    benchmark::DoNotOptimize(r.leaf);
  }
}
BENCHMARK(BM_Traverse)->Unit(benchmark::kMicrosecond);

void BM_ExecutionTick(benchmark::State& state) {
  // one control-loop tick: emphasis update, reach/presence check and traversal
  schema::SchemaExecution run(make_schema("m"));
  const schema::ObjectObservation seen[] = {{"bottle", Pose::from({0.6, 0.1, 0.8}, Eigen::Quaterniond::Identity())},
                                            {"cup", Pose::from({0.6, -0.3, 0.8}, Eigen::Quaterniond::Identity())}};
  const Pose hand = Pose::from({0.9, 0.1, 0.9}, Eigen::Quaterniond::Identity());
  for (auto _ : state) benchmark::DoNotOptimize(run.tick(hand, seen));
}
BENCHMARK(BM_ExecutionTick)->Unit(benchmark::kMicrosecond);

void BM_DmpTrajectory(benchmark::State& state) {
  const auto [t, p] = shaped_demo();
  const motion::MotionPrimitive primitive = motion::MotionPrimitive::fit(t, p);
  const Pose object = Pose::from({0.6, 0.1, 0.8}, Eigen::Quaterniond::Identity());
  const Pose start = object * p.front();
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto traj = primitive.generate_in_world(start, object, kDt);
    samples = traj.size();
    benchmark::DoNotOptimize(traj.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_DmpTrajectory)->Unit(benchmark::kMicrosecond);

void BM_LdsTrajectory(benchmark::State& state) {
  motion::LdsParameters params;
  params.goal = Pose::from({0.0, 0.0, 0.1}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())));
  params.gain = 2.0;
  params.max_speed = 0.5;
  params.duration = kDuration;
  const motion::MotionPrimitive primitive(motion::LinearPrimitive{motion::Lds(params), std::nullopt});
  const Pose object = Pose::from({0.6, 0.1, 0.8}, Eigen::Quaterniond::Identity());
  const Pose start = Pose::from({0.9, -0.2, 1.1}, Eigen::Quaterniond::Identity());
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto traj = primitive.generate_in_world(start, object, kDt);
    samples = traj.size();
    benchmark::DoNotOptimize(traj.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_LdsTrajectory)->Unit(benchmark::kMicrosecond);

void BM_FitDmpPrimitive(benchmark::State& state) {
  // learning cost of one shaped segment (not a paper figure; shows fitting is cheap too)
  const auto [t, p] = shaped_demo();
  for (auto _ : state) benchmark::DoNotOptimize(motion::MotionPrimitive::fit(t, p));
}
BENCHMARK(BM_FitDmpPrimitive)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  // our own flag first, the rest goes to Google Benchmark
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--db=", 5) == 0)
      g_db_path = argv[i] + 5;
    else
      args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_db_path.empty()) std::filesystem::remove(database_path());
  return 0;
}
