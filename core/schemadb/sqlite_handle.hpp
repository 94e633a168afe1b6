#pragma once
// RAII wrappers for the SQLite C API: one owner per connection and per prepared statement,
// every return code checked and turned into a SchemaDatabaseError that names the file.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace octamp::schemadb {

/// A database problem, with the file it concerns and a kind callers can branch on.
class SchemaDatabaseError : public std::runtime_error {
 public:
  enum class Kind {
    CannotOpen,      ///< missing file without create, permissions, bad directory
    NotADatabase,    ///< the file is not an SQLite database at all
    Corrupt,         ///< SQLite or the integrity check found damage
    Locked,          ///< another connection holds a lock past the busy timeout
    Foreign,         ///< an SQLite database, but not an octamp schema database
    NewerVersion,    ///< written by a newer octamp; not touched
    NeedsMigration,  ///< older version and migration was not allowed
    Duplicate,       ///< the key or label is already stored (never overwritten silently)
    ReadOnly,        ///< a write on a read-only database
    Io,              ///< disk full, I/O error
    Other,
  };

  SchemaDatabaseError(Kind kind, const std::string& path, const std::string& cause);

  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& cause() const { return cause_; }

 private:
  Kind kind_;
  std::string path_;
  std::string cause_;
};

/// Maps an SQLite result code to an error kind.
[[nodiscard]] SchemaDatabaseError::Kind kind_of_sqlite_code(int code);

namespace detail {
struct ConnectionCloser {
  void operator()(sqlite3* db) const;
};
struct StatementFinalizer {
  void operator()(sqlite3_stmt* s) const;
};
}  // namespace detail

/// One open connection. Move-only.
class Connection {
 public:
  /// @throws SchemaDatabaseError (CannotOpen, …) naming `path`.
  Connection(const std::string& path, int flags, int busy_timeout_ms);

  [[nodiscard]] sqlite3* get() const { return db_.get(); }
  [[nodiscard]] const std::string& path() const { return path_; }
  /// Runs SQL without results. @throws SchemaDatabaseError.
  void exec(const char* sql) const;
  /// Throws the error for `code` with the connection's last message and `what` as context.
  [[noreturn]] void fail(int code, std::string_view what) const;

 private:
  std::unique_ptr<sqlite3, detail::ConnectionCloser> db_;
  std::string path_;
};

/// A prepared statement, reset on every run. Move-only; must not outlive its connection.
class Statement {
 public:
  Statement(const Connection& connection, const char* sql);

  Statement& bind(int index, std::string_view text);
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind_null(int index);
  /// Advances; true while a row is available. @throws SchemaDatabaseError.
  bool step();
  /// Runs a statement that returns no rows.
  void run();
  /// Clears bindings and rewinds, ready for the next use.
  void reset();

  [[nodiscard]] std::string_view text(int column) const;
  [[nodiscard]] std::int64_t integer(int column) const;
  [[nodiscard]] double real(int column) const;
  [[nodiscard]] bool is_null(int column) const;

 private:
  const Connection* connection_;
  std::unique_ptr<sqlite3_stmt, detail::StatementFinalizer> stmt_;
  std::string sql_;
};

/// BEGIN IMMEDIATE … COMMIT; rolls back when destroyed uncommitted (an exception mid-write).
class Transaction {
 public:
  explicit Transaction(const Connection& connection);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void commit();

 private:
  const Connection& connection_;
  bool done_ = false;
};

}  // namespace octamp::schemadb
