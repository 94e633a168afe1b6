// The SQLite schema database: round trip, reopen, abstraction and SA lookups, duplicates,
// migration, and the files it must refuse without touching them (corrupt, foreign, newer,
// locked), plus recovery from a writer that died mid-transaction.
#include <gtest/gtest.h>

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/schema/schema_builder.hpp"
#include "core/schemadb/schema_database.hpp"
#include "learning_fixtures.hpp"

namespace octamp::schemadb {
namespace {

namespace fs = std::filesystem;
using schema::ActionContextKey;
using schema::SymbolicAction;
using Kind = SchemaDatabaseError::Kind;

// A schema with one linear and one shaped leaf, grounded from synthetic segments.
schema::Schema grounded(const std::string& label) {
  const schema::Schema abstract = schema::make_abstract_schema(label, "bottle", {"holding(hand, bottle)"});
  demonstration::Segment approach;
  const auto straight = testing::make_straight_demo(Pose::from({0.4, 0, 0.1}, Eigen::Quaterniond::Identity()),
                                                    Pose::from({0.15, 0, 0.1}, Eigen::Quaterniond::Identity()), 1.0, 100.0);
  approach.times = straight.times;
  approach.poses = straight.poses;
  demonstration::Segment pour;
  const auto shaped = testing::make_shaped_demo({0.15, 0, 0.1}, {0.05, 0, 0.12}, 2.0, 100.0);
  pour.times = shaped.times;
  pour.poses = shaped.poses;
  pour.gripper_at_end = motion::GripperCommand::Open;
  return schema::ground_schema(abstract, {approach, pour});
}

// "-" is the empty action, as in ActionContextKey::str()
ActionContextKey key_of(const std::string& pre, const std::string& now, const std::string& post) {
  const auto action = [](const std::string& a) { return a == "-" ? SymbolicAction{} : SymbolicAction::parse(a); };
  return ActionContextKey{action(pre), action(now), action(post)};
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
    dir = fs::temp_directory_path() /
          ("octamp_schemadb_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    path = dir / "schemata.sqlite";
  }
  void TearDown() override { fs::remove_all(dir); }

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
    for (int i = 0; i < 20; ++i)
      db.insert(key_of("-", "pick-top b" + std::to_string(i) + " t", "-"), key, grounded("m" + std::to_string(i)));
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
  EXPECT_EQ(db.layout_version(), 2);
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

TEST_F(SchemaDatabaseTest, WriterDyingMidTransactionLosesOnlyThatWrite) {
  {
    SchemaDatabase db(path.string());
    db.insert(key, key, grounded("kept"));
  }
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // half of an insert, then the process dies without committing or closing
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(db, "BEGIN IMMEDIATE; INSERT INTO schemata (label, target_object, knowledge_base, created_at) "
                     "VALUES ('orphan', 'x', 'schema(orphan, [], TRUE)', '');",
                 nullptr, nullptr, nullptr);
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  SchemaDatabase db(path.string());
  EXPECT_EQ(db.size(), 1);
  EXPECT_FALSE(db.find_by_label("orphan").has_value());
  EXPECT_EQ(db.find(key)->schema, grounded("kept"));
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

}  // namespace
}  // namespace octamp::schemadb
