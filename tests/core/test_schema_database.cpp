// The SQLite schema database: round trip, reopen, abstraction and SA lookups, duplicates,
// migration, and the files it must refuse without touching them (corrupt, foreign, newer,
// locked), plus recovery from a writer killed in the middle of a stream of inserts.
#include <gtest/gtest.h>

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <thread>
#include <vector>

#include "core/schema/schema_builder.hpp"
#include "core/schemadb/schema_database.hpp"
#include "learning_fixtures.hpp"
#include "tests/scratch_path.hpp"

namespace octamp::schemadb {
namespace {

namespace fs = std::filesystem;
using schema::ActionContextKey;
using schema::SymbolicAction;
using Kind = SchemaDatabaseError::Kind;

// A schema with one linear and one shaped leaf, grounded from synthetic segments.
schema::Schema grounded(const std::string& label, const std::string& target = "bottle", double pour_y = 0.0) {
  const schema::Schema abstract = schema::make_abstract_schema(label, target, {"holding(hand, " + target + ")"});
  demonstration::Segment approach;
  const auto straight = testing::make_straight_demo(Pose::from({0.4, 0, 0.1}, Eigen::Quaterniond::Identity()),
                                                    Pose::from({0.15, 0, 0.1}, Eigen::Quaterniond::Identity()), 1.0, 100.0);
  approach.times = straight.times;
  approach.poses = straight.poses;
  demonstration::Segment pour;
  const auto shaped = testing::make_shaped_demo({0.15, 0, 0.1}, {0.05, pour_y, 0.12}, 2.0, 100.0);
  pour.times = shaped.times;
  pour.poses = shaped.poses;
  pour.gripper_at_end = motion::GripperCommand::Open;
  return schema::ground_schema(abstract, {approach, pour});
}

// "-" is the empty action, as in ActionContextKey::str()
ActionContextKey key_of(const std::string& pre, const std::string& now, const std::string& post) {
  const auto action = [](const std::string& a) { return a == "-" ? SymbolicAction{} : SymbolicAction::parse(a); };
  return ActionContextKey{action(pre), action(now), action(post), schema::KeyKind::Context, {}, {}};
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void raw_exec(const fs::path& p, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(p.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &err);
  const std::string msg = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << msg;
}

// A file of an older layout (2 to 4) as octamp wrote it before, holding one empty-handed schema
// "old" under "- | pick-side bottle table | -": the layout-1 DDL plus the migrations of its time.
void write_old_layout(const fs::path& p, int version) {
  fs::remove(p);
  raw_exec(p, layout_v1_sql());
  raw_exec(p, (std::string("ALTER TABLE schemata ADD COLUMN created_at TEXT NOT NULL DEFAULT ''; "
                           "CREATE TABLE demonstrations (id INTEGER PRIMARY KEY, schema_id INTEGER NOT NULL REFERENCES "
                           "schemata(id) ON DELETE CASCADE, source TEXT NOT NULL, recorded_at TEXT NOT NULL, sample_count "
                           "INTEGER NOT NULL, duration REAL NOT NULL, stored_at TEXT NOT NULL); ") +
               (version >= 3 ? "ALTER TABLE schemata ADD COLUMN held_grasp TEXT; " : "") +
               (version >= 4 ? "ALTER TABLE action_contexts ADD COLUMN failed_replays INTEGER NOT NULL DEFAULT 0; "
                               "CREATE TABLE refused_actions (id INTEGER PRIMARY KEY, state TEXT NOT NULL, action TEXT "
                               "NOT NULL, cause TEXT NOT NULL, created_at TEXT NOT NULL, UNIQUE (state, action)); "
                             : "") +
               "PRAGMA application_id = " +
               std::to_string(SchemaDatabase::kApplicationId) + "; PRAGMA user_version = " + std::to_string(version) + ";")
                  .c_str());
  raw_exec(p, "INSERT INTO schemata (id, label, target_object, knowledge_base) VALUES (1, 'old', 'bottle', "
              "'schema(old(bottle), [], holding(hand, bottle))\n'); INSERT INTO action_contexts (kind, key_pre, "
              "key_now, key_post, seen_pre, seen_now, seen_post, schema_id) VALUES ('context', '', "
              "'pick-side bottle table', '', '', 'pick-side bottle table', '', 1);");
}

Kind open_error(const fs::path& p, OpenOptions options = {}) {
  try {
    SchemaDatabase db(p.string(), options);
  } catch (const SchemaDatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << "the message names the file";
    return e.kind();
  }
  ADD_FAILURE() << "opening " << p << " should have failed";
  return Kind::Other;
}

class SchemaDatabaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = octamp::test::test_folder();
    path = dir / "schemata.sqlite";
  }

  fs::path dir;
  fs::path path;
  ActionContextKey key = key_of("place-top cup table", "pick-side bottle table", "pour water bottle cup");
};

TEST_F(SchemaDatabaseTest, RoundTripAndReopen) {
  const schema::Schema s = grounded("m1");
  const Provenance provenance{"oracle", "2026-12-12T18:00:00Z", 301, 3.0};
  std::int64_t id = 0;
  {
    SchemaDatabase db(path.string());
    EXPECT_EQ(db.layout_version(), SchemaDatabase::kLayoutVersion);
    EXPECT_EQ(db.size(), 0);
    id = db.insert(key, key, s, provenance);
    EXPECT_EQ(db.size(), 1);
  }
  SchemaDatabase db(path.string());
  const auto found = db.find(key);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->id, id);
  EXPECT_EQ(found->key, key);
  EXPECT_EQ(found->observed, key);
  EXPECT_EQ(found->schema, s);  // tree, conditions, gripper commands and exact primitive text
  ASSERT_TRUE(found->provenance.has_value());
  EXPECT_EQ(found->provenance->source, "oracle");
  EXPECT_EQ(found->provenance->sample_count, 301);
  EXPECT_DOUBLE_EQ(found->provenance->duration, 3.0);
  EXPECT_FALSE(found->created_at.empty());
  // the reloaded primitive generates the very same motion
  const auto* before = s.leaves()[1];
  const auto* after = found->schema.leaves()[1];
  ASSERT_TRUE(after->primitive.has_value());
  EXPECT_EQ(after->primitive->kind(), motion::PrimitiveKind::Shaped);
  EXPECT_EQ(after->gripper_at_end, motion::GripperCommand::Open);
  const auto a = before->primitive->generate(Pose::identity(), 0.002);
  const auto b = after->primitive->generate(Pose::identity(), 0.002);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.back().pose.position, b.back().pose.position);
  EXPECT_TRUE(db.find_by_label("m1").has_value());
  EXPECT_FALSE(db.find(key_of("-", "pick-side bottle table", "-")).has_value());
}

TEST_F(SchemaDatabaseTest, AbstractedKeysMatchAcrossBoxColours) {
  const auto colours = schema::abstraction_from_map({{"whiteb", "box"}, {"blueb", "box"}, {"greenb", "box"}});
  const auto seen = key_of("place-top whiteb tablem", "pick-top greenb tabler", "place-top greenb whiteb");
  SchemaDatabase db(path.string());
  db.insert(schema::abstract(seen, colours), seen, grounded("stack1"));
  const auto other = key_of("place-top blueb tablem", "pick-top whiteb tabler", "place-top whiteb blueb");
  const auto found = db.find(schema::abstract(other, colours));
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->observed, seen);
  EXPECT_FALSE(db.find(other).has_value()) << "unabstracted keys must not match";
}

TEST_F(SchemaDatabaseTest, SingleActionBaselineIsKeptApart) {
  SchemaDatabase db(path.string());
  db.insert(key, key, grounded("ctx"));
  EXPECT_FALSE(db.find_single_action(key.now).has_value());
  db.insert(ActionContextKey::single_action(key.now), key, grounded("sa"));
  const auto sa = db.find_single_action(key.now);
  ASSERT_TRUE(sa.has_value());
  EXPECT_EQ(sa->schema.label(), "sa");
  EXPECT_EQ(db.find(key)->schema.label(), "ctx");
  EXPECT_EQ(db.keys_for_action(key.now).size(), 2u);
}

TEST_F(SchemaDatabaseTest, AWindowKeyIsStoredApartFromItsNeighboursKeyAndComesBackWhole) {
  SchemaDatabase db(path.string());
  const std::vector<SymbolicAction> plan{SymbolicAction::parse("pick-top whiteb blueb"), SymbolicAction::parse("place-top whiteb tablel"),
                                         SymbolicAction::parse("pick-top blueb greenb"), SymbolicAction::parse("place-top blueb tabler")};
  const ActionContextKey wide = schema::context_window(plan, 1, 2);
  ASSERT_EQ(wide.later.size(), 1u);
  db.insert(schema::context_at(plan, 1), schema::context_at(plan, 1), grounded("narrow"));
  db.insert(wide, wide, grounded("wide"));
  const auto found = db.find(wide);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->schema.label(), "wide");
  EXPECT_EQ(found->key, wide);
  EXPECT_EQ(found->observed, wide);
  EXPECT_EQ(db.find(schema::context_at(plan, 1))->schema.label(), "narrow");
  const auto keys = db.keys_for_action(wide.now);
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[1], wide);
}

TEST_F(SchemaDatabaseTest, DuplicatesAreRefusedAndLeaveNoTrace) {
  SchemaDatabase db(path.string());
  db.insert(key, key, grounded("m1"));
  try {
    db.insert(key, key, grounded("m2"));
    FAIL() << "duplicate key accepted";
  } catch (const SchemaDatabaseError& e) {
    EXPECT_EQ(e.kind(), Kind::Duplicate);
    EXPECT_NE(std::string(e.what()).find("already stored"), std::string::npos);
  }
  try {
    db.insert(key_of("-", "pick-side bottle table", "-"), key, grounded("m1"));
    FAIL() << "duplicate label accepted";
  } catch (const SchemaDatabaseError& e) {
    EXPECT_EQ(e.kind(), Kind::Duplicate);
  }
  EXPECT_EQ(db.size(), 1);
  EXPECT_FALSE(db.find_by_label("m2").has_value());
  EXPECT_EQ(db.find(key)->schema, grounded("m1"));
}

TEST_F(SchemaDatabaseTest, ReplaceIsTheExplicitOverwrite) {
  SchemaDatabase db(path.string());
  const schema::Schema abstract = schema::make_abstract_schema("m1", "bottle", {"holding(hand, bottle)"});
  db.insert(key, key, abstract);
  EXPECT_FALSE(db.find(key)->schema.is_grounded());
  db.replace(key, grounded("m1"), Provenance{"oracle", "t", 10, 1.0});
  const auto found = db.find(key);
  EXPECT_TRUE(found->schema.is_grounded());
  EXPECT_EQ(found->schema, grounded("m1"));
  EXPECT_EQ(found->provenance->source, "oracle");
  EXPECT_THROW(db.replace(key_of("-", "x", "-"), abstract), SchemaDatabaseError);
}

TEST_F(SchemaDatabaseTest, CorruptFileIsReportedAndNotOverwritten) {
  {
    SchemaDatabase db(path.string());
    for (int i = 0; i < 20; ++i) {
      // appended, not "literal" + std::to_string(i): GCC 12 -O3 warns (-Wstringop-overflow, a
      // false positive) on the operator+ that inserts into the temporary
      std::string action = "pick-top b", mark = "m";
      action.append(std::to_string(i)).append(" t");
      mark.append(std::to_string(i));
      db.insert(key_of("-", action, "-"), key, grounded(mark));
    }
  }
  std::string bytes = read_bytes(path);
  ASSERT_GT(bytes.size(), 3 * 4096u);
  for (std::size_t i = 4096; i < 3 * 4096; i += 7) bytes[i] = static_cast<char>(0xA5);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  const Kind kind = open_error(path);
  EXPECT_TRUE(kind == Kind::Corrupt || kind == Kind::NotADatabase) << static_cast<int>(kind);
  EXPECT_EQ(read_bytes(path), bytes);
}

TEST_F(SchemaDatabaseTest, NonDatabaseFileIsReportedAndNotOverwritten) {
  const std::string text = "this is a results file, not a database\n" + std::string(2000, 'x');
  std::ofstream(path, std::ios::binary) << text;
  EXPECT_EQ(open_error(path), Kind::NotADatabase);
  EXPECT_EQ(read_bytes(path), text);
}

TEST_F(SchemaDatabaseTest, ForeignSqliteFileIsRefused) {
  raw_exec(path, "CREATE TABLE measurements (t REAL, value REAL); INSERT INTO measurements VALUES (1, 2);");
  const std::string before = read_bytes(path);
  EXPECT_EQ(open_error(path), Kind::Foreign);
  EXPECT_EQ(read_bytes(path), before);
  raw_exec(path, "PRAGMA application_id = 1234;");
  EXPECT_EQ(open_error(path), Kind::Foreign);
}

TEST_F(SchemaDatabaseTest, NewerLayoutIsRefused) {
  { SchemaDatabase db(path.string()); }
  raw_exec(path, "PRAGMA user_version = 99;");
  EXPECT_EQ(open_error(path), Kind::NewerVersion);
}

TEST_F(SchemaDatabaseTest, LayoutOneIsMigrated) {
  raw_exec(path, layout_v1_sql());
  raw_exec(path, ("PRAGMA application_id = " + std::to_string(SchemaDatabase::kApplicationId) + "; PRAGMA user_version = 1;").c_str());
  const std::string kb = "schema(old(bottle), [], holding(hand, bottle))\n";
  raw_exec(path, ("INSERT INTO schemata (id, label, target_object, knowledge_base) VALUES (1, 'old', 'bottle', '" + kb +
                  "'); INSERT INTO action_contexts (kind, key_pre, key_now, key_post, seen_pre, seen_now, seen_post, "
                  "schema_id) VALUES ('context', '', 'pick-side bottle table', '', '', 'pick-side bottle table', '', 1);")
                     .c_str());
  OpenOptions no_migration;
  no_migration.allow_migration = false;
  EXPECT_EQ(open_error(path, no_migration), Kind::NeedsMigration);

  SchemaDatabase db(path.string());
  EXPECT_EQ(db.layout_version(), SchemaDatabase::kLayoutVersion);
  const auto found = db.find(key_of("-", "pick-side bottle table", "-"));
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->schema.label(), "old");
  EXPECT_FALSE(found->provenance.has_value());
  db.insert(key, key, grounded("new"), Provenance{"oracle", "t", 1, 1.0});
  EXPECT_EQ(db.find(key)->provenance->source, "oracle");
}

TEST_F(SchemaDatabaseTest, LockedDatabaseGivesAClearError) {
  { SchemaDatabase db(path.string()); }
  sqlite3* other = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &other), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(other, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
  OpenOptions quick;
  quick.busy_timeout_ms = 50;
  EXPECT_EQ(open_error(path, quick), Kind::Locked);
  ASSERT_EQ(sqlite3_exec(other, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);

  // open first, then another writer takes the lock: the write fails cleanly and can be retried
  SchemaDatabase db(path.string(), quick);
  ASSERT_EQ(sqlite3_exec(other, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  try {
    db.insert(key, key, grounded("m1"));
    FAIL() << "write under another writer's lock succeeded";
  } catch (const SchemaDatabaseError& e) {
    EXPECT_EQ(e.kind(), Kind::Locked);
    EXPECT_NE(std::string(e.what()).find("locked"), std::string::npos) << e.what();
  }
  ASSERT_EQ(sqlite3_exec(other, "ROLLBACK", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(other);
  db.insert(key, key, grounded("m1"));
  EXPECT_EQ(db.size(), 1);
}

TEST_F(SchemaDatabaseTest, AnExclusiveOpenerKeepsEveryOtherConnectionOutUntilItCloses) {
  OpenOptions exclusive;
  exclusive.exclusive = true;
  exclusive.busy_timeout_ms = 50;
  std::optional<SchemaDatabase> first(std::in_place, path.string(), exclusive);
  first->insert(key, key, grounded("m1"));

  // a second learner, exclusive or not, and even a plain reader are kept out with the reason
  for (const bool second_exclusive : {true, false}) {
    OpenOptions second;
    second.exclusive = second_exclusive;
    second.busy_timeout_ms = 50;
    try {
      SchemaDatabase db(path.string(), second);
      FAIL() << "a second connection opened a database held exclusively";
    } catch (const SchemaDatabaseError& e) {
      EXPECT_EQ(e.kind(), Kind::Locked);
      EXPECT_NE(std::string(e.what()).find("in use by another process"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
  sqlite3* reader = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &reader), SQLITE_OK);
  sqlite3_busy_timeout(reader, 50);
  EXPECT_EQ(sqlite3_exec(reader, "SELECT count(*) FROM sqlite_schema", nullptr, nullptr, nullptr) & 0xff, SQLITE_BUSY);
  sqlite3_close(reader);

  // the holder itself still stores and copies (a batch checkpoints through it)
  first->insert(key_of("-", "pick-top b t", "-"), key_of("-", "pick-top b t", "-"), grounded("m2"));
  first->copy_to((dir / "copy.sqlite").string());
  first.reset();
  SchemaDatabase after(path.string(), exclusive);
  EXPECT_EQ(after.size(), 2);
  EXPECT_EQ(SchemaDatabase((dir / "copy.sqlite").string()).size(), 2);
}

// The i-th schema the killed writer below stores: its own label, key, observed key, motion (the
// shaped segment's goal depends on i, so rows of different schemata cannot pass for each other)
// and provenance.
struct WriterRecord {
  ActionContextKey key;
  ActionContextKey observed;
  schema::Schema schema;
  Provenance provenance;
};

WriterRecord writer_record(int i) {
  const std::string n = std::to_string(i);
  WriterRecord r;
  r.key = key_of("-", "pick-top b" + n + " t", "-");
  r.observed = key_of("place-top cup t", "pick-top b" + n + " t", "pour water b" + n + " cup");
  r.schema = grounded("w" + n, "b" + n, 0.001 * i);
  r.provenance = Provenance{"writer-" + n, "2026-01-01T00:00:" + std::to_string(10 + i % 50) + "Z", 100 + i, 1.0 + 0.25 * i};
  return r;
}

// What the writer tells the parent after an insert has returned (so after its commit).
struct Committed {
  std::int64_t index;
  std::int64_t id;
};

std::int64_t raw_count(const fs::path& p, const char* sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(p.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql, -1, &st, nullptr), SQLITE_OK) << sql;
  std::int64_t n = -1;
  if (st && sqlite3_step(st) == SQLITE_ROW) n = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(db);
  return n;
}

std::string integrity_check(const fs::path& p) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(p.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &st, nullptr), SQLITE_OK);
  std::string out;
  while (st && sqlite3_step(st) == SQLITE_ROW) out += reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  sqlite3_finalize(st);
  sqlite3_close(db);
  return out;
}

// A stored schema is complete when everything insert() wrote comes back equal.
void expect_complete(const SchemaDatabase& db, const WriterRecord& r, std::optional<std::int64_t> id) {
  SCOPED_TRACE(r.schema.label());
  const auto found = db.find(r.key);
  ASSERT_TRUE(found.has_value());
  if (id) {
    EXPECT_EQ(found->id, *id);
  }
  EXPECT_EQ(found->key, r.key);
  EXPECT_EQ(found->observed, r.observed);
  EXPECT_EQ(found->schema, r.schema);  // tree, conditions, gripper commands, exact primitive text
  ASSERT_EQ(found->schema.leaves().size(), 2u);
  ASSERT_TRUE(found->schema.leaves()[1]->primitive.has_value());
  EXPECT_EQ(motion::serialize(*found->schema.leaves()[1]->primitive), motion::serialize(*r.schema.leaves()[1]->primitive));
  ASSERT_TRUE(found->provenance.has_value());
  EXPECT_EQ(found->provenance->source, r.provenance.source);
  EXPECT_EQ(found->provenance->recorded_at, r.provenance.recorded_at);
  EXPECT_EQ(found->provenance->sample_count, r.provenance.sample_count);
  EXPECT_EQ(found->provenance->duration, r.provenance.duration);
  EXPECT_FALSE(found->created_at.empty());
  const auto by_label = db.find_by_label(r.schema.label());
  ASSERT_TRUE(by_label.has_value());
  EXPECT_EQ(by_label->id, found->id);
}

TEST_F(SchemaDatabaseTest, WriterKilledMidStreamLosesAtMostTheWriteInProgress) {
  constexpr int kKillAfter = 20;    // reported commits before the kill
  const fs::path file = octamp::test::scratch_path("killed-writer.sqlite");
  fs::remove(file);
  fs::remove(fs::path(file.string() + "-journal"));
  // writer_record(i) is a pure function of i: the writer inserts exactly what the parent later
  // expects to read, and it never runs out, so it cannot finish before the kill however slowly
  // the parent gets scheduled
  const std::uint32_t seed = std::random_device{}();
  SCOPED_TRACE("kill-point seed " + std::to_string(seed));
  RecordProperty("kill_point_seed", std::to_string(seed));

  int pipe_fd[2];
  ASSERT_EQ(::pipe(pipe_fd), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipe_fd[0]);
    int code = 0;
    try {
      SchemaDatabase db(file.string());  // default options: synchronous = FULL, as in use
      for (int i = 0;; ++i) {
        const WriterRecord r = writer_record(i);
        const std::int64_t id = db.insert(r.key, r.observed, r.schema, r.provenance);
        const Committed c{i, id};  // 16 bytes < PIPE_BUF: written whole or not at all
        if (::write(pipe_fd[1], &c, sizeof c) != static_cast<ssize_t>(sizeof c)) ::_exit(4);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "writer: %s\n", e.what());
      code = 2;
    } catch (...) {
      code = 2;
    }
    ::_exit(code);
  }
  ::close(pipe_fd[1]);
  std::vector<Committed> reported;
  std::vector<std::chrono::steady_clock::time_point> arrivals;
  std::mt19937 random(seed);
  bool killed = false;
  Committed c{};
  for (;;) {
    const ssize_t n = ::read(pipe_fd[0], &c, sizeof c);
    if (n == 0) break;  // writer gone, pipe drained
    if (n < 0 && errno == EINTR) continue;
    ASSERT_EQ(n, static_cast<ssize_t>(sizeof c));
    reported.push_back(c);
    arrivals.push_back(std::chrono::steady_clock::now());
    if (!killed && static_cast<int>(reported.size()) >= kKillAfter) {
      // land anywhere in the next insert or two: wait a random fraction of the time one takes
      const auto per_insert = (arrivals.back() - arrivals.front()) / (arrivals.size() - 1);
      std::uniform_real_distribution<double> fraction(0.0, 1.5);
      std::this_thread::sleep_for(std::chrono::duration_cast<std::chrono::nanoseconds>(per_insert * fraction(random)));
      ASSERT_EQ(::kill(child, SIGKILL), 0);
      killed = true;  // keep reading: commits reported before the kill landed count too
    }
  }
  ::close(pipe_fd[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the writer should die by SIGKILL, exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1)
      << " (2: the insert threw, 4: the pipe broke)";
  ASSERT_GE(static_cast<int>(reported.size()), kKillAfter);
  const auto k = static_cast<std::int64_t>(reported.size());
  const bool hot_journal = fs::exists(file.string() + "-journal") && fs::file_size(file.string() + "-journal") > 0;
  for (std::int64_t i = 0; i < k; ++i) ASSERT_EQ(reported[i].index, i) << "reports come in insertion order";

  std::optional<SchemaDatabase> reopened;
  try {
    reopened.emplace(file.string());
  } catch (const SchemaDatabaseError& e) {
    FAIL() << "the file the writer died in must open: " << e.what();
  }
  const SchemaDatabase& db = *reopened;
  const std::int64_t stored = db.size();
  std::printf("writer killed after %lld reported commits; %lld stored; hot journal left: %s\n",
              static_cast<long long>(k), static_cast<long long>(stored), hot_journal ? "yes" : "no");
  EXPECT_TRUE(stored == k || stored == k + 1) << stored << " stored, " << k << " reported";
  for (std::int64_t i = 0; i < k; ++i) expect_complete(db, writer_record(static_cast<int>(i)), reported[i].id);
  // the insert in progress at the kill either committed whole or left nothing
  const WriterRecord next = writer_record(static_cast<int>(k));
  if (stored == k + 1) {
    expect_complete(db, next, std::nullopt);
  } else {
    EXPECT_FALSE(db.find(next.key).has_value());
    EXPECT_FALSE(db.find_by_label(next.schema.label()).has_value());
  }
  for (std::int64_t i = k + 1; i < k + 20; ++i) {
    ASSERT_FALSE(db.find(writer_record(static_cast<int>(i)).key).has_value()) << i;
  }
  // no partial rows anywhere: every table holds exactly the complete schemata
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM schemata"), stored);
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM action_contexts"), stored);
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM segments"), 2 * stored);
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM demonstrations"), stored);
  EXPECT_EQ(integrity_check(file), "ok");
  reopened.reset();
  fs::remove(file);
  fs::remove(fs::path(file.string() + "-journal"));
}

TEST_F(SchemaDatabaseTest, DefaultPathLivesUnderResultsAndFoldersAreCreated) {
  const std::string p = default_database_path((dir / "results" / "run1").string());
  EXPECT_EQ(fs::path(p).filename(), "schemata.sqlite");
  SchemaDatabase db(p);
  EXPECT_TRUE(fs::exists(p));
}

TEST_F(SchemaDatabaseTest, ReadOnlyAndMissingFiles) {
  OpenOptions no_create;
  no_create.create_if_missing = false;
  EXPECT_EQ(open_error(path, no_create), Kind::CannotOpen);
  EXPECT_FALSE(fs::exists(path));
  { SchemaDatabase db(path.string()); }
  OpenOptions read_only;
  read_only.read_only = true;
  SchemaDatabase db(path.string(), read_only);
  try {
    db.insert(key, key, grounded("m1"));
    FAIL() << "write on a read-only database succeeded";
  } catch (const SchemaDatabaseError& e) {
    EXPECT_EQ(e.kind(), Kind::ReadOnly);
  }
}

// A schema learned with a cup in the hand keeps its grasp to the bit; a layout-2 file gains the
// column on migration and reads its schemata as empty-handed; a damaged grasp is a corrupt row.
TEST_F(SchemaDatabaseTest, TheHeldGraspIsStoredExactlyMigratedAndChecked) {
  schema::Schema with_cup = grounded("turn");
  with_cup.held = schema::HeldGrasp{Pose::from({0.01, -0.002, 0.1}, Eigen::Quaterniond(0.7, 0.1, -0.7, 0.1)),
                                    Pose::from({0.03, 0.04, 0.09}, Eigen::Quaterniond(0.9, 0.0, 0.1, 0.3))};
  {
    SchemaDatabase db(path.string());
    db.insert(key, key, with_cup);
    const auto other = key_of("-", "pick-side cup table", "-");
    db.insert(other, other, grounded("empty-handed"));
  }
  {
    SchemaDatabase db(path.string());
    const auto found = db.find(key);
    ASSERT_TRUE(found && found->schema.held);
    EXPECT_EQ(found->schema, with_cup);
    EXPECT_EQ(schema::serialize(*found->schema.held), schema::serialize(*with_cup.held));
    EXPECT_FALSE(db.find(key_of("-", "pick-side cup table", "-"))->schema.held.has_value());
    // replacing without a grasp clears it
    db.replace(key, grounded("turn"));
    EXPECT_FALSE(db.find(key)->schema.held.has_value());
    db.replace(key, with_cup);
  }
  raw_exec(path, "UPDATE schemata SET held_grasp = '0 0 0 1 0 0 0 0 0 0 2 0 0 0' WHERE label = 'turn';");
  try {
    SchemaDatabase db(path.string());
    (void)db.find(key);
    ADD_FAILURE() << "a grasp with a quaternion of length 2 was read";
  } catch (const SchemaDatabaseError& e) {
    EXPECT_EQ(e.kind(), Kind::Corrupt);
    EXPECT_NE(std::string(e.what()).find("'turn'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unit quaternion"), std::string::npos) << e.what();
  }

  // a layout-2 file: the layout-1 DDL plus the first migration, as octamp wrote it before
  write_old_layout(path, 2);
  SchemaDatabase db(path.string());
  EXPECT_EQ(db.layout_version(), SchemaDatabase::kLayoutVersion);
  const auto old = db.find(key_of("-", "pick-side bottle table", "-"));
  ASSERT_TRUE(old.has_value());
  EXPECT_FALSE(old->schema.held.has_value());
  db.insert(key, key, with_cup);
  EXPECT_EQ(db.find(key)->schema, with_cup);
}

TEST_F(SchemaDatabaseTest, TheDemonstrationsFrameYawIsStoredExactlyMigratedAndChecked) {
  schema::Schema turned = grounded("turned");
  turned.frame_yaw = -0.2468013579;
  {
    SchemaDatabase db(path.string());
    db.insert(key, key, turned);
    const auto other = key_of("-", "pick-side cup table", "-");
    db.insert(other, other, grounded("by-hand"));
  }
  {
    SchemaDatabase db(path.string());
    const auto found = db.find(key);
    ASSERT_TRUE(found && found->schema.frame_yaw);
    EXPECT_EQ(*found->schema.frame_yaw, *turned.frame_yaw) << "stored to the bit";
    EXPECT_EQ(found->schema, turned);
    EXPECT_FALSE(db.find(key_of("-", "pick-side cup table", "-"))->schema.frame_yaw.has_value());
    // replacing with a schema made without one clears it
    db.replace(key, grounded("turned"));
    EXPECT_FALSE(db.find(key)->schema.frame_yaw.has_value());
    db.replace(key, turned);
    EXPECT_EQ(db.find(key)->schema, turned);
  }
  raw_exec(path, "UPDATE schemata SET frame_yaw = 1e999 WHERE label = 'turned';");
  try {
    SchemaDatabase db(path.string());
    (void)db.find(key);
    ADD_FAILURE() << "an infinite frame yaw was read";
  } catch (const SchemaDatabaseError& e) {
    EXPECT_EQ(e.kind(), Kind::Corrupt);
    EXPECT_NE(std::string(e.what()).find("'turned'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("frame yaw"), std::string::npos) << e.what();
  }

  // a layout-4 file: its schemata have none and replay in the frame nearest the table's x
  write_old_layout(path, 4);
  SchemaDatabase db(path.string());
  EXPECT_EQ(db.layout_version(), SchemaDatabase::kLayoutVersion);
  const auto old = db.find(key_of("-", "pick-side bottle table", "-"));
  ASSERT_TRUE(old.has_value());
  EXPECT_FALSE(old->schema.frame_yaw.has_value());
  db.insert(key, key, turned);
  EXPECT_EQ(db.find(key)->schema, turned);
}

TEST_F(SchemaDatabaseTest, RefusedActionsAreStoredOncePerStateKeptAcrossReopeningAndMigrated) {
  const std::vector<std::string> state = {"(under whitec tablel)", "(in hand bottle)", "(on tablem redc)"};
  const auto pour = SymbolicAction::parse("pour whitec bottle tablel");
  {
    SchemaDatabase db(path.string());
    EXPECT_TRUE(db.refusals().empty());
    EXPECT_TRUE(db.refuse({state, pour, "teacher: carry over: not reachable", {}}));
    // the same action in the same state (facts in any order) is one refusal, the first cause kept
    EXPECT_FALSE(db.refuse({{state[2], state[0], state[1]}, pour, "another cause", {}}));
    // another state, or another action, is another
    EXPECT_TRUE(db.refuse({{state[0], state[1]}, pour, "teacher: lower: not reachable", {}}));
    EXPECT_TRUE(db.refuse({state, SymbolicAction::parse("place-side bottle tabler"), "x", {}}));
    EXPECT_THROW((void)db.refuse({{"(on a\nb)"}, pour, "x", {}}), SchemaDatabaseError);
    EXPECT_EQ(db.size(), 0) << "refusals are no action contexts";
  }
  SchemaDatabase db(path.string());
  const auto r = db.refusals();
  ASSERT_EQ(r.size(), 3U);
  std::vector<std::string> sorted = state;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(r[0].state, sorted);
  EXPECT_EQ(r[0].action, pour);
  EXPECT_EQ(r[0].cause, "teacher: carry over: not reachable");
  EXPECT_EQ(r[0].created_at.size(), 20U) << r[0].created_at;
  EXPECT_EQ(r[1].state.size(), 2U);
  EXPECT_EQ(r[2].action.str(), "place-side bottle tabler");
  // a copy carries them
  const fs::path copy = path.parent_path() / "copy.sqlite";
  fs::remove(copy);
  db.copy_to(copy.string());
  EXPECT_EQ(SchemaDatabase(copy.string()).refusals().size(), 3U);
  fs::remove(copy);

  OpenOptions ro;
  ro.read_only = true;
  SchemaDatabase reader(path.string(), ro);
  EXPECT_EQ(reader.refusals().size(), 3U);
  try {
    (void)reader.refuse({state, SymbolicAction::parse("pick-side redc tablem"), "x", {}});
    ADD_FAILURE() << "a read-only database stored a refusal";
  } catch (const SchemaDatabaseError& e) {
    EXPECT_EQ(e.kind(), Kind::ReadOnly);
  }

  // a damaged row is named, not read as some other action
  raw_exec(path, "UPDATE refused_actions SET action = '((' WHERE id = 1;");
  try {
    (void)SchemaDatabase(path.string()).refusals();
    ADD_FAILURE() << "an unreadable refused action was read";
  } catch (const SchemaDatabaseError& e) {
    EXPECT_EQ(e.kind(), Kind::Corrupt);
    EXPECT_NE(std::string(e.what()).find("refused action"), std::string::npos) << e.what();
  }

  // a layout-3 file, as octamp wrote it before: migrated to one with no refusals and no failed replays
  write_old_layout(path, 3);
  SchemaDatabase migrated(path.string());
  EXPECT_EQ(migrated.layout_version(), SchemaDatabase::kLayoutVersion);
  EXPECT_TRUE(migrated.refusals().empty());
  const auto old_key = key_of("-", "pick-side bottle table", "-");
  ASSERT_TRUE(migrated.find(old_key).has_value());
  EXPECT_EQ(migrated.find(old_key)->failed_replays, 0);
  EXPECT_TRUE(migrated.refuse({state, pour, "c", {}}));
}

TEST_F(SchemaDatabaseTest, FailedReplaysAreCountedUntilTheSchemaIsDemonstratedAgain) {
  SchemaDatabase db(path.string());
  db.insert(key, key, grounded("pour"));
  EXPECT_EQ(db.find(key)->failed_replays, 0);
  EXPECT_EQ(db.count_failed_replay(key), 1);
  EXPECT_EQ(db.count_failed_replay(key), 2);
  EXPECT_EQ(SchemaDatabase(path.string()).find(key)->failed_replays, 2) << "kept in the file";
  const auto other = key_of("-", "pick-side bottle table", "-");
  db.insert(other, other, grounded("other"));
  EXPECT_EQ(db.find(other)->failed_replays, 0) << "counted per context";
  db.replace(key, grounded("pour", "bottle", 0.1));
  EXPECT_EQ(db.find(key)->failed_replays, 0) << "a new demonstration starts afresh";
  try {
    (void)db.count_failed_replay(key_of("-", "pick-top cup table", "-"));
    ADD_FAILURE() << "a failed replay of a context never stored was counted";
  } catch (const SchemaDatabaseError& e) {
    EXPECT_EQ(e.kind(), Kind::Other);
  }
}

}  // namespace
}  // namespace octamp::schemadb
