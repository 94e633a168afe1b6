#pragma once
// The persistent store of action contexts, their schemata, the schemata's motion primitives and
// where each came from, in one SQLite file (default results/schemata.sqlite). Lookup is by an
// action-context key the caller has already abstracted (e.g. box colours mapped to "box"), or
// by a_now alone for the single-action baseline.
//
// Safety: every write is one transaction, so a crash loses at most the write in progress. A file
// that is not SQLite, is damaged, belongs to another program, or was written by a newer octamp
// raises SchemaDatabaseError and is left untouched; an older layout is migrated in a
// transaction. Nothing stored is ever replaced except through replace().
// Not thread-safe: one SchemaDatabase per thread (SQLite serialises writers across processes).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/demonstration/demonstration_record.hpp"
#include "core/schema/behaviour.hpp"
#include "core/schema/symbolic_action.hpp"
#include "core/schemadb/refused_action.hpp"
#include "core/schemadb/sqlite_handle.hpp"

namespace octamp::schemadb {

/// Where a schema's motions came from.
struct Provenance {
  std::string source;        ///< e.g. "oracle", "human", a demonstration file
  std::string recorded_at;   ///< ISO-8601 UTC of the demonstration
  std::int64_t sample_count = 0;
  double duration = 0.0;     ///< s
};

/// One stored action context with its schema.
struct StoredSchema {
  std::int64_t id = 0;
  schema::ActionContextKey key;        ///< abstracted key it is found under
  schema::ActionContextKey observed;   ///< the grounded actions it was learned from
  schema::Schema schema;               ///< primitives and gripper commands attached
  std::optional<Provenance> provenance;
  std::string created_at;              ///< ISO-8601 UTC when stored
  std::int64_t failed_replays = 0;     ///< replays that failed since the schema was last demonstrated
};

/// How to open a database file.
struct OpenOptions {
  bool create_if_missing = true;
  bool read_only = false;
  bool allow_migration = true;   ///< false: an older file raises NeedsMigration instead
  bool verify_integrity = true;  ///< run PRAGMA quick_check on open (linear in file size)
  int busy_timeout_ms = 2000;    ///< how long to wait for another writer's lock
  /// true: every commit reaches the disk (PRAGMA synchronous = FULL). false trades that for
  /// speed (synchronous = OFF): a crash of the process still loses at most the write in
  /// progress, a power loss may lose recent writes. For scratch files and benchmarks.
  bool sync_to_disk = true;
  /// true: the connection takes SQLite's exclusive lock when it opens and keeps it until it
  /// closes (locking_mode = EXCLUSIVE), so no other process reads or writes the file meanwhile.
  /// A learner that stores what it misses must be the only one: a second writer would store its
  /// own schema under a key the first is about to store, and a reader would see a database
  /// that changes under it. A second exclusive opener waits busy_timeout_ms, then gets Locked.
  bool exclusive = false;
};

/// The schema database. Move-only (it owns a connection and its prepared statements).
class SchemaDatabase {
 public:
  /// Layout version written by this build; user_version in the file.
  static constexpr int kLayoutVersion = 5;
  /// PRAGMA application_id marking octamp files ("OCTP").
  static constexpr std::int32_t kApplicationId = 0x4F435450;

  /// Opens `path`, creating it (and its parent folders) and initialising it if missing or
  /// empty and allowed.
  /// @throws SchemaDatabaseError naming the file and the cause.
  explicit SchemaDatabase(const std::string& path, OpenOptions options = {});
  ~SchemaDatabase();
  SchemaDatabase(SchemaDatabase&&) noexcept;
  SchemaDatabase& operator=(SchemaDatabase&&) noexcept;
  SchemaDatabase(const SchemaDatabase&) = delete;
  SchemaDatabase& operator=(const SchemaDatabase&) = delete;

  /// Stores a new action context with its schema (abstract or grounded); returns its id.
  /// @throws SchemaDatabaseError Duplicate if the key or the schema label is already stored.
  std::int64_t insert(const schema::ActionContextKey& key, const schema::ActionContextKey& observed,
                      const schema::Schema& schema, const std::optional<Provenance>& provenance = std::nullopt);
  /// Replaces the schema stored under `key` (e.g. an abstract one, now demonstrated), which
  /// starts again with no failed replays.
  /// @throws SchemaDatabaseError Other if nothing is stored under `key`.
  void replace(const schema::ActionContextKey& key, const schema::Schema& schema,
               const std::optional<Provenance>& provenance = std::nullopt);

  /// The schema stored under exactly this (already abstracted) key.
  [[nodiscard]] std::optional<StoredSchema> find(const schema::ActionContextKey& key) const;
  /// The single-action baseline: the schema stored under ActionContextKey::single_action(now).
  [[nodiscard]] std::optional<StoredSchema> find_single_action(const schema::SymbolicAction& now) const {
    return find(schema::ActionContextKey::single_action(now));
  }
  [[nodiscard]] std::optional<StoredSchema> find_by_label(const std::string& label) const;
  /// Every stored key whose a_now is `now`, in insertion order.
  [[nodiscard]] std::vector<schema::ActionContextKey> keys_for_action(const schema::SymbolicAction& now) const;
  [[nodiscard]] std::int64_t size() const;

  /// Counts one failed replay of the schema stored under `key`; returns the count since it was
  /// last demonstrated. @throws SchemaDatabaseError Other if nothing is stored under `key`.
  std::int64_t count_failed_replay(const schema::ActionContextKey& key);

  /// Stores an action the teacher could not perform in a state (its state sorted here); a
  /// second refusal of the same action in the same state keeps the first. Returns whether it
  /// was new. @throws SchemaDatabaseError when read-only or a fact is malformed.
  bool refuse(RefusedAction refusal);
  /// Every refused action, in the order stored.
  [[nodiscard]] std::vector<RefusedAction> refusals() const;
  /// Writes a consistent copy of the whole database to `path` (SQLite's VACUUM INTO), e.g. a
  /// batch's checkpoint after each problem. `path` must not exist.
  /// @throws SchemaDatabaseError naming both files.
  void copy_to(const std::string& path) const;

  [[nodiscard]] const std::string& path() const;
  /// Layout version of the file as opened (after any migration).
  [[nodiscard]] int layout_version() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// "<results_dir>/schemata.sqlite", the default place of the database.
[[nodiscard]] std::string default_database_path(const std::string& results_dir = "results");

/// Provenance of a demonstration record: its source, time, sample count and duration.
[[nodiscard]] Provenance provenance_of(const demonstration::DemonstrationRecord& record);

/// The layout-1 DDL, kept so migrations can be tested against real old files.
[[nodiscard]] const char* layout_v1_sql();

}  // namespace octamp::schemadb
