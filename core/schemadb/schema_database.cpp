#include "core/schemadb/schema_database.hpp"

#include <sqlite3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <algorithm>
#include <map>

#include "core/motion/primitive.hpp"
#include "core/schema/knowledge_base.hpp"

namespace octamp::schemadb {

using Kind = SchemaDatabaseError::Kind;
using schema::ActionContextKey;
using schema::KeyKind;
using schema::SymbolicAction;

namespace {

std::string in_use_message(int waited_ms) {
  return "is in use by another process (a running `octamp run` or `octamp solve` holds it); waited " +
         std::to_string(waited_ms) + " ms. Wait for it to finish, or work on a copy";
}

// Layout 1: action contexts, schemata (knowledge-base text) and segment primitives.
constexpr const char* kLayoutV1 = R"sql(
CREATE TABLE schemata (
  id INTEGER PRIMARY KEY,
  label TEXT NOT NULL UNIQUE,
  target_object TEXT NOT NULL,
  knowledge_base TEXT NOT NULL
);
CREATE TABLE action_contexts (
  id INTEGER PRIMARY KEY,
  kind TEXT NOT NULL CHECK (kind IN ('context', 'single-action')),
  key_pre TEXT NOT NULL, key_now TEXT NOT NULL, key_post TEXT NOT NULL,
  seen_pre TEXT NOT NULL, seen_now TEXT NOT NULL, seen_post TEXT NOT NULL,
  schema_id INTEGER NOT NULL UNIQUE REFERENCES schemata(id) ON DELETE CASCADE,
  UNIQUE (kind, key_pre, key_now, key_post)
);
CREATE INDEX action_contexts_by_now ON action_contexts(key_now);
CREATE TABLE segments (
  schema_id INTEGER NOT NULL REFERENCES schemata(id) ON DELETE CASCADE,
  leaf_label TEXT NOT NULL,
  position INTEGER NOT NULL,
  primitive_kind TEXT NOT NULL,
  primitive TEXT NOT NULL,
  gripper_at_end TEXT NOT NULL,
  PRIMARY KEY (schema_id, leaf_label)
);
)sql";

// Layout 2 adds provenance: when a schema was stored and which demonstration grounded it.
constexpr const char* kMigrate1To2 = R"sql(
ALTER TABLE schemata ADD COLUMN created_at TEXT NOT NULL DEFAULT '';
CREATE TABLE demonstrations (
  id INTEGER PRIMARY KEY,
  schema_id INTEGER NOT NULL REFERENCES schemata(id) ON DELETE CASCADE,
  source TEXT NOT NULL,
  recorded_at TEXT NOT NULL,
  sample_count INTEGER NOT NULL,
  duration REAL NOT NULL,
  stored_at TEXT NOT NULL
);
CREATE INDEX demonstrations_by_schema ON demonstrations(schema_id);
)sql";

// Layout 3 adds the grasp a schema's demonstration began with (NULL: the hand was empty), which
// a replay maps its motion through (core/schema/held_grasp.hpp). Older schemata read as
// empty-handed, which is how they were always replayed.
constexpr const char* kMigrate2To3 = R"sql(
ALTER TABLE schemata ADD COLUMN held_grasp TEXT;
)sql";

// Layout 4 adds the actions the teacher could not perform, with the state each was asked in
// (core/schemadb/refused_action.hpp), which the planner avoids, and per action context the
// replays that failed since its schema was demonstrated. Older files have neither.
constexpr const char* kMigrate3To4 = R"sql(
ALTER TABLE action_contexts ADD COLUMN failed_replays INTEGER NOT NULL DEFAULT 0;
CREATE TABLE refused_actions (
  id INTEGER PRIMARY KEY,
  state TEXT NOT NULL,
  action TEXT NOT NULL,
  cause TEXT NOT NULL,
  created_at TEXT NOT NULL,
  UNIQUE (state, action)
);
)sql";

// Layout 5 adds the yaw of the target's frame when a schema's demonstration began (NULL for
// older schemata, which replay in the frame nearest the table's x axis as before).
constexpr const char* kMigrate4To5 = R"sql(
ALTER TABLE schemata ADD COLUMN frame_yaw REAL;
)sql";

// migrations[v - 1] upgrades layout v to v + 1; a new layout appends one entry
constexpr const char* kMigrations[] = {kMigrate1To2, kMigrate2To3, kMigrate3To4, kMigrate4To5};
static_assert(std::size(kMigrations) == SchemaDatabase::kLayoutVersion - 1);

// One statement returns the context, its schema, the latest provenance and one row per segment,
// so a lookup takes SQLite's file lock once rather than once per table.
constexpr const char* kSelectStored = R"sql(
SELECT ac.id, ac.kind, ac.key_pre, ac.key_now, ac.key_post, ac.seen_pre, ac.seen_now, ac.seen_post,
       s.id, s.knowledge_base, s.created_at,
       d.source, d.recorded_at, d.sample_count, d.duration,
       g.leaf_label, g.primitive, g.gripper_at_end, s.held_grasp, ac.failed_replays, s.frame_yaw
FROM action_contexts ac
JOIN schemata s ON s.id = ac.schema_id
LEFT JOIN demonstrations d ON d.id = (SELECT max(id) FROM demonstrations WHERE schema_id = s.id)
LEFT JOIN segments g ON g.schema_id = s.id
)sql";

std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void bind_held(Statement& st, int index, const schema::Schema& s) {
  if (s.held) st.bind(index, schema::serialize(*s.held));
  else st.bind_null(index);
}

void bind_frame_yaw(Statement& st, int index, const schema::Schema& s) {
  if (s.frame_yaw) st.bind(index, *s.frame_yaw);
  else st.bind_null(index);
}

const char* kind_text(KeyKind k) { return k == KeyKind::SingleAction ? "single-action" : "context"; }

std::string hex32(std::int64_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", static_cast<unsigned>(v));
  return buf;
}

}  // namespace

const char* layout_v1_sql() { return kLayoutV1; }

std::string default_database_path(const std::string& results_dir) {
  return (std::filesystem::path(results_dir) / "schemata.sqlite").string();
}

Provenance provenance_of(const demonstration::DemonstrationRecord& record) {
  return Provenance{record.source, record.recorded_at, static_cast<std::int64_t>(record.samples.size()),
                    record.duration()};
}

struct SchemaDatabase::Impl {
  Connection db;
  int version = 0;
  bool read_only = false;
  // prepared once, reused by every call: a query is then only binding and stepping
  std::optional<Statement> by_key, by_label, keys_by_now, count, refusals;

  Impl(const std::string& path, int flags, int timeout) : db(path, flags, timeout) {}

  [[noreturn]] void fail(Kind kind, const std::string& cause) const { throw SchemaDatabaseError(kind, db.path(), cause); }

  std::int64_t single_integer(const char* sql) {
    Statement s(db, sql);
    if (!s.step()) fail(Kind::Other, std::string("no result from '") + sql + "'");
    return s.integer(0);
  }

  void prepare() {
    by_key.emplace(db, (std::string(kSelectStored) +
                        "WHERE ac.kind = ?1 AND ac.key_pre = ?2 AND ac.key_now = ?3 AND ac.key_post = ?4 "
                        "ORDER BY g.position")
                           .c_str());
    by_label.emplace(db, (std::string(kSelectStored) + "WHERE s.label = ?1 ORDER BY g.position").c_str());
    keys_by_now.emplace(db, "SELECT kind, key_pre, key_now, key_post FROM action_contexts WHERE key_now = ?1 ORDER BY id");
    count.emplace(db, "SELECT count(*) FROM action_contexts");
    refusals.emplace(db, "SELECT state, action, cause, created_at FROM refused_actions ORDER BY id");
  }

  std::optional<StoredSchema> load(Statement& q) {
    if (!q.step()) {
      q.reset();
      return std::nullopt;
    }
    StoredSchema out;
    std::string kb_text;
    struct Row {
      std::string leaf, primitive, gripper;
    };
    std::vector<Row> rows;
    try {
      out.id = q.integer(0);
      const auto kind = q.text(1) == "single-action" ? KeyKind::SingleAction : KeyKind::Context;
      out.key = ActionContextKey::from_texts(q.text(2), q.text(3), q.text(4), kind);
      out.observed = ActionContextKey::from_texts(q.text(5), q.text(6), q.text(7), kind);
    } catch (const std::invalid_argument& e) {
      q.reset();
      fail(Kind::Corrupt, std::string("stored action context is unreadable: ") + e.what());
    }
    kb_text = q.text(9);
    out.created_at = q.text(10);
    const std::string held_text(q.text(18));
    out.failed_replays = q.integer(19);
    const std::optional<double> frame_yaw = q.is_null(20) ? std::nullopt : std::optional<double>(q.real(20));
    if (!q.text(11).empty() || q.integer(13) != 0)
      out.provenance = Provenance{std::string(q.text(11)), std::string(q.text(12)), q.integer(13), q.real(14)};
    // one row per segment (a single row of NULLs for an abstract schema)
    do {
      if (!q.text(15).empty()) rows.push_back({std::string(q.text(15)), std::string(q.text(16)), std::string(q.text(17))});
    } while (q.step());
    q.reset();

    try {
      out.schema = schema::parse_schema(kb_text, db.path() + " (action context " + std::to_string(out.id) + ")");
    } catch (const schema::KnowledgeBaseError& e) {
      fail(Kind::Corrupt, std::string("stored schema text is malformed: ") + e.what());
    }
    if (frame_yaw && !std::isfinite(*frame_yaw))
      fail(Kind::Corrupt, "schema '" + out.schema.label() + "': the frame yaw is not a finite number");
    out.schema.frame_yaw = frame_yaw;
    if (!held_text.empty()) {
      try {
        out.schema.held = schema::parse_held_grasp(held_text);
      } catch (const std::invalid_argument& e) {
        fail(Kind::Corrupt, "schema '" + out.schema.label() + "': " + e.what());
      }
    }
    // attach primitives to the leaves they belong to
    std::map<std::string, schema::Behaviour*, std::less<>> leaves;
    collect(out.schema.root, leaves);
    for (const Row& row : rows) {
      const auto it = leaves.find(row.leaf);
      if (it == leaves.end())
        fail(Kind::Corrupt, "segment row for '" + row.leaf + "' matches no leaf of schema '" + out.schema.label() + "'");
      try {
        it->second->primitive = motion::deserialize_primitive(row.primitive);
        it->second->gripper_at_end = motion::parse_gripper_command(row.gripper);
      } catch (const std::invalid_argument& e) {
        fail(Kind::Corrupt, "segment '" + row.leaf + "' is unreadable: " + e.what());
      }
    }
    return out;
  }

  static void collect(schema::Behaviour& b, std::map<std::string, schema::Behaviour*, std::less<>>& out) {
    if (b.is_leaf()) out.emplace(b.label, &b);
    for (auto& c : b.children) collect(c, out);
  }

  void write_schema_body(std::int64_t schema_id, const schema::Schema& s, const std::optional<Provenance>& provenance) {
    Statement seg(db,
                  "INSERT INTO segments (schema_id, leaf_label, position, primitive_kind, primitive, gripper_at_end) "
                  "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    std::int64_t position = 0;
    for (const schema::Behaviour* leaf : s.leaves()) {
      if (!leaf->primitive) continue;
      seg.bind(1, schema_id).bind(2, leaf->label).bind(3, position++);
      seg.bind(4, motion::to_string(leaf->primitive->kind())).bind(5, motion::serialize(*leaf->primitive));
      seg.bind(6, motion::to_string(leaf->gripper_at_end));
      seg.run();
    }
    if (provenance) {
      Statement d(db,
                  "INSERT INTO demonstrations (schema_id, source, recorded_at, sample_count, duration, stored_at) "
                  "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
      d.bind(1, schema_id).bind(2, provenance->source).bind(3, provenance->recorded_at);
      d.bind(4, provenance->sample_count).bind(5, provenance->duration).bind(6, now_utc());
      d.run();
    }
  }

  void require_writable() const {
    if (read_only) fail(Kind::ReadOnly, "opened read-only; writes are refused");
  }
};

SchemaDatabase::SchemaDatabase(const std::string& path, OpenOptions options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (!exists && !options.create_if_missing)
    throw SchemaDatabaseError(Kind::CannotOpen, path, "does not exist (and creating it was not requested)");
  if (exists && fs::is_directory(path, ec)) throw SchemaDatabaseError(Kind::CannotOpen, path, "is a directory");
  if (!exists && options.read_only)
    throw SchemaDatabaseError(Kind::CannotOpen, path, "does not exist (cannot create a read-only database)");
  if (!exists) {
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::exists(parent, ec) && !fs::create_directories(parent, ec))
      throw SchemaDatabaseError(Kind::CannotOpen, path, "cannot create folder '" + parent.string() + "': " + ec.message());
  }

  const int flags = options.read_only ? SQLITE_OPEN_READONLY
                                      : SQLITE_OPEN_READWRITE | (options.create_if_missing ? SQLITE_OPEN_CREATE : 0);
  impl_ = std::make_unique<Impl>(path, flags, options.busy_timeout_ms);
  impl_->read_only = options.read_only;
  Impl& d = *impl_;

  // identify the file before touching it: reading the header is where SQLite notices a
  // non-database, a damaged header or a lock held by another writer
  std::int64_t app_id = 0, version = 0, tables = 0;
  try {
    app_id = d.single_integer("PRAGMA application_id");
    version = d.single_integer("PRAGMA user_version");
    tables = d.single_integer("SELECT count(*) FROM sqlite_schema");
  } catch (const SchemaDatabaseError& e) {
    if (e.kind() == Kind::NotADatabase)
      d.fail(Kind::NotADatabase, "is not an SQLite database, or its header is damaged; left untouched (" + e.cause() + ")");
    if (e.kind() == Kind::Corrupt) d.fail(Kind::Corrupt, "is damaged; left untouched (" + e.cause() + ")");
    if (e.kind() == Kind::Locked) d.fail(Kind::Locked, in_use_message(options.busy_timeout_ms));
    throw;
  }

  const bool fresh = app_id == 0 && tables == 0;
  if (!fresh && app_id != kApplicationId) {
    if (app_id != 0)
      d.fail(Kind::Foreign, "belongs to another application (application_id " + hex32(app_id) +
                                ", octamp is " + hex32(kApplicationId) + "); left untouched");
    d.fail(Kind::Foreign, "is an SQLite database that octamp did not create (" + std::to_string(tables) +
                              " schema objects, no octamp application id); left untouched");
  }
  if (!fresh && options.verify_integrity) {
    Statement check(d.db, "PRAGMA quick_check");
    std::string problems;
    while (check.step())
      if (check.text(0) != "ok") problems += (problems.empty() ? "" : "; ") + std::string(check.text(0));
    if (!problems.empty()) d.fail(Kind::Corrupt, "failed the integrity check; left untouched (" + problems + ")");
  }

  if (fresh) {
    if (options.read_only) d.fail(Kind::ReadOnly, "is empty and was opened read-only, so it cannot be initialised");
    Transaction t(d.db);
    d.db.exec(kLayoutV1);
    for (const char* m : kMigrations) d.db.exec(m);
    d.db.exec(("PRAGMA application_id = " + std::to_string(kApplicationId)).c_str());
    d.db.exec(("PRAGMA user_version = " + std::to_string(kLayoutVersion)).c_str());
    t.commit();
    version = kLayoutVersion;
  } else if (version > kLayoutVersion) {
    d.fail(Kind::NewerVersion, "has layout version " + std::to_string(version) + ", newer than this build's " +
                                   std::to_string(kLayoutVersion) + "; left untouched");
  } else if (version < 1) {
    d.fail(Kind::Corrupt, "carries octamp's application id but no layout version; left untouched");
  } else if (version < kLayoutVersion) {
    if (options.read_only || !options.allow_migration)
      d.fail(Kind::NeedsMigration, "has layout version " + std::to_string(version) + " and needs migration to " +
                                       std::to_string(kLayoutVersion) + ", which was not allowed");
    // all steps in one transaction: an interrupted upgrade leaves the old layout intact
    Transaction t(d.db);
    for (auto v = version; v < kLayoutVersion; ++v) d.db.exec(kMigrations[v - 1]);
    d.db.exec(("PRAGMA user_version = " + std::to_string(kLayoutVersion)).c_str());
    t.commit();
    version = kLayoutVersion;
  }
  d.version = static_cast<int>(version);
  d.db.exec("PRAGMA foreign_keys = ON");
  d.db.exec(options.sync_to_disk ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = OFF");
  if (options.exclusive && !options.read_only) {
    // in exclusive locking mode the first write transaction's lock is never released, so an
    // empty one claims the file now rather than at the first store, minutes into a run
    d.db.exec("PRAGMA locking_mode = EXCLUSIVE");
    try {
      d.db.exec("BEGIN EXCLUSIVE");
      d.db.exec("COMMIT");
    } catch (const SchemaDatabaseError& e) {
      if (e.kind() != Kind::Locked) throw;
      d.fail(Kind::Locked, in_use_message(options.busy_timeout_ms));
    }
  }
  d.prepare();
}

SchemaDatabase::~SchemaDatabase() = default;
SchemaDatabase::SchemaDatabase(SchemaDatabase&&) noexcept = default;
SchemaDatabase& SchemaDatabase::operator=(SchemaDatabase&&) noexcept = default;

const std::string& SchemaDatabase::path() const { return impl_->db.path(); }
int SchemaDatabase::layout_version() const { return impl_->version; }

std::int64_t SchemaDatabase::insert(const ActionContextKey& key, const ActionContextKey& observed,
                                    const schema::Schema& s, const std::optional<Provenance>& provenance) {
  Impl& d = *impl_;
  d.require_writable();
  const std::string kb = schema::print_schema(s);  // validates names before any write
  Transaction t(d.db);
  {
    Statement q(d.db, "SELECT id FROM action_contexts WHERE kind = ?1 AND key_pre = ?2 AND key_now = ?3 AND key_post = ?4");
    q.bind(1, kind_text(key.kind)).bind(2, key.before_text()).bind(3, key.now.str()).bind(4, key.after_text());
    if (q.step())
      d.fail(Kind::Duplicate, "an action context with key '" + key.str() + "' is already stored (id " +
                                  std::to_string(q.integer(0)) + "); use replace() to overwrite it");
  }
  {
    Statement q(d.db, "SELECT id FROM schemata WHERE label = ?1");
    q.bind(1, s.label());
    if (q.step()) d.fail(Kind::Duplicate, "a schema labelled '" + s.label() + "' is already stored");
  }
  Statement ins(d.db,
                "INSERT INTO schemata (label, target_object, knowledge_base, created_at, held_grasp, frame_yaw) "
                "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  ins.bind(1, s.label()).bind(2, s.root.object).bind(3, kb).bind(4, now_utc());
  bind_held(ins, 5, s);
  bind_frame_yaw(ins, 6, s);
  ins.run();
  const std::int64_t schema_id = sqlite3_last_insert_rowid(d.db.get());
  Statement ac(d.db,
               "INSERT INTO action_contexts (kind, key_pre, key_now, key_post, seen_pre, seen_now, seen_post, schema_id) "
               "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  ac.bind(1, kind_text(key.kind)).bind(2, key.before_text()).bind(3, key.now.str()).bind(4, key.after_text());
  ac.bind(5, observed.before_text()).bind(6, observed.now.str()).bind(7, observed.after_text()).bind(8, schema_id);
  ac.run();
  const std::int64_t id = sqlite3_last_insert_rowid(d.db.get());
  d.write_schema_body(schema_id, s, provenance);
  t.commit();
  return id;
}

void SchemaDatabase::replace(const ActionContextKey& key, const schema::Schema& s,
                             const std::optional<Provenance>& provenance) {
  Impl& d = *impl_;
  d.require_writable();
  const std::string kb = schema::print_schema(s);
  Transaction t(d.db);
  Statement q(d.db, "SELECT schema_id FROM action_contexts WHERE kind = ?1 AND key_pre = ?2 AND key_now = ?3 AND key_post = ?4");
  q.bind(1, kind_text(key.kind)).bind(2, key.before_text()).bind(3, key.now.str()).bind(4, key.after_text());
  if (!q.step()) d.fail(Kind::Other, "nothing is stored under '" + key.str() + "' to replace");
  const std::int64_t schema_id = q.integer(0);
  q.reset();
  Statement other(d.db, "SELECT id FROM schemata WHERE label = ?1 AND id != ?2");
  other.bind(1, s.label()).bind(2, schema_id);
  if (other.step()) d.fail(Kind::Duplicate, "a different action context already uses schema label '" + s.label() + "'");
  Statement up(d.db,
               "UPDATE schemata SET label = ?1, target_object = ?2, knowledge_base = ?3, created_at = ?4, held_grasp = ?6, "
               "frame_yaw = ?7 WHERE id = ?5");
  up.bind(1, s.label()).bind(2, s.root.object).bind(3, kb).bind(4, now_utc()).bind(5, schema_id);
  bind_held(up, 6, s);
  bind_frame_yaw(up, 7, s);
  up.run();
  Statement fresh(d.db, "UPDATE action_contexts SET failed_replays = 0 WHERE schema_id = ?1");
  fresh.bind(1, schema_id);
  fresh.run();
  Statement del(d.db, "DELETE FROM segments WHERE schema_id = ?1");
  del.bind(1, schema_id);
  del.run();
  d.write_schema_body(schema_id, s, provenance);
  t.commit();
}

std::optional<StoredSchema> SchemaDatabase::find(const ActionContextKey& key) const {
  Statement& q = *impl_->by_key;
  q.bind(1, kind_text(key.kind)).bind(2, key.before_text()).bind(3, key.now.str()).bind(4, key.after_text());
  return impl_->load(q);
}

std::optional<StoredSchema> SchemaDatabase::find_by_label(const std::string& label) const {
  Statement& q = *impl_->by_label;
  q.bind(1, label);
  return impl_->load(q);
}

std::vector<ActionContextKey> SchemaDatabase::keys_for_action(const SymbolicAction& now) const {
  Statement& q = *impl_->keys_by_now;
  q.bind(1, now.str());
  std::vector<ActionContextKey> out;
  while (q.step())
    out.push_back(ActionContextKey::from_texts(q.text(1), q.text(2), q.text(3),
                                               q.text(0) == "single-action" ? KeyKind::SingleAction : KeyKind::Context));
  q.reset();
  return out;
}

std::int64_t SchemaDatabase::size() const {
  Statement& q = *impl_->count;
  const std::int64_t n = q.step() ? q.integer(0) : 0;
  q.reset();
  return n;
}

std::int64_t SchemaDatabase::count_failed_replay(const ActionContextKey& key) {
  Impl& d = *impl_;
  d.require_writable();
  Transaction t(d.db);
  Statement up(d.db,
               "UPDATE action_contexts SET failed_replays = failed_replays + 1 "
               "WHERE kind = ?1 AND key_pre = ?2 AND key_now = ?3 AND key_post = ?4 RETURNING failed_replays");
  up.bind(1, kind_text(key.kind)).bind(2, key.before_text()).bind(3, key.now.str()).bind(4, key.after_text());
  if (!up.step()) d.fail(Kind::Other, "nothing is stored under '" + key.str() + "' to count a failed replay of");
  const std::int64_t n = up.integer(0);
  up.reset();
  t.commit();
  return n;
}

namespace {

// one fact per line: facts hold spaces, never line breaks
std::string state_text(const std::vector<std::string>& state) {
  std::string out;
  for (const auto& f : state) {
    if (f.find('\n') != std::string::npos || f.empty())
      throw std::invalid_argument("refused action's state holds a malformed fact '" + f + "'");
    out += (out.empty() ? "" : "\n") + f;
  }
  return out;
}

}  // namespace

bool SchemaDatabase::refuse(RefusedAction refusal) {
  Impl& d = *impl_;
  d.require_writable();
  std::sort(refusal.state.begin(), refusal.state.end());
  std::string state;
  try {
    state = state_text(refusal.state);
  } catch (const std::invalid_argument& e) {
    d.fail(Kind::Other, e.what());
  }
  Transaction t(d.db);
  Statement ins(d.db,
                "INSERT OR IGNORE INTO refused_actions (state, action, cause, created_at) VALUES (?1, ?2, ?3, ?4)");
  ins.bind(1, state).bind(2, refusal.action.str()).bind(3, refusal.cause).bind(4, now_utc());
  ins.run();
  const bool stored = sqlite3_changes(d.db.get()) > 0;
  t.commit();
  return stored;
}

std::vector<RefusedAction> SchemaDatabase::refusals() const {
  Statement& q = *impl_->refusals;
  std::vector<RefusedAction> out;
  while (q.step()) {
    RefusedAction r;
    const std::string state(q.text(0));
    for (std::size_t begin = 0; begin < state.size();) {
      const std::size_t end = std::min(state.find('\n', begin), state.size());
      r.state.emplace_back(state.substr(begin, end - begin));
      begin = end + 1;
    }
    try {
      r.action = SymbolicAction::parse(q.text(1));
    } catch (const std::invalid_argument& e) {
      q.reset();
      impl_->fail(Kind::Corrupt, std::string("stored refused action is unreadable: ") + e.what());
    }
    r.cause = q.text(2);
    r.created_at = q.text(3);
    out.push_back(std::move(r));
  }
  q.reset();
  return out;
}

void SchemaDatabase::copy_to(const std::string& path) const {
  std::string quoted = "'";
  for (const char c : path) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  quoted += "'";
  try {
    impl_->db.exec(("VACUUM INTO " + quoted).c_str());
  } catch (const SchemaDatabaseError& e) {
    throw SchemaDatabaseError(e.kind(), this->path(), "cannot copy the database to " + path + ": " + e.cause());
  }
}

}  // namespace octamp::schemadb
