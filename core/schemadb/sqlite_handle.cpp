#include "core/schemadb/sqlite_handle.hpp"

#include <sqlite3.h>

#include <cstring>

namespace octamp::schemadb {

SchemaDatabaseError::SchemaDatabaseError(Kind kind, const std::string& path, const std::string& cause)
    : std::runtime_error("schema database '" + path + "': " + cause), kind_(kind), path_(path), cause_(cause) {}

SchemaDatabaseError::Kind kind_of_sqlite_code(int code) {
  using K = SchemaDatabaseError::Kind;
  switch (code & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED: return K::Locked;
    case SQLITE_CORRUPT: return K::Corrupt;
    case SQLITE_NOTADB: return K::NotADatabase;
    case SQLITE_CANTOPEN:
    case SQLITE_PERM:
    case SQLITE_AUTH: return K::CannotOpen;
    case SQLITE_CONSTRAINT: return K::Duplicate;
    case SQLITE_READONLY: return K::ReadOnly;
    case SQLITE_FULL:
    case SQLITE_IOERR: return K::Io;
    default: return K::Other;
  }
}

namespace detail {
void ConnectionCloser::operator()(sqlite3* db) const { sqlite3_close_v2(db); }
void StatementFinalizer::operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
}  // namespace detail

Connection::Connection(const std::string& path, int flags, int busy_timeout_ms) : path_(path) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
  db_.reset(raw);  // owned even on failure: sqlite3_open_v2 allocates a handle to report through
  if (rc != SQLITE_OK) fail(rc, "cannot open");
  sqlite3_extended_result_codes(db_.get(), 1);
  sqlite3_busy_timeout(db_.get(), busy_timeout_ms);
}

void Connection::exec(const char* sql) const {
  const int rc = sqlite3_exec(db_.get(), sql, nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) fail(rc, sql);
}

void Connection::fail(int code, std::string_view what) const {
  std::string cause(what);
  const auto kind = kind_of_sqlite_code(code);
  if (kind == SchemaDatabaseError::Kind::Locked) cause += ": the database is locked by another connection";
  cause += " (sqlite: ";
  cause += db_ ? sqlite3_errmsg(db_.get()) : sqlite3_errstr(code);
  // an I/O error says little by itself; the system's reason ("No space left on device", "File
  // too large") is what the user can act on
  if (const int sys = db_ ? sqlite3_system_errno(db_.get()) : 0; sys != 0 && kind == SchemaDatabaseError::Kind::Io)
    cause += std::string(": ") + std::strerror(sys);
  cause += ")";
  throw SchemaDatabaseError(kind, path_, cause);
}

Statement::Statement(const Connection& connection, const char* sql) : connection_(&connection), sql_(sql) {
  sqlite3_stmt* raw = nullptr;
  const int rc = sqlite3_prepare_v3(connection.get(), sql, -1, SQLITE_PREPARE_PERSISTENT, &raw, nullptr);
  stmt_.reset(raw);
  if (rc != SQLITE_OK) connection.fail(rc, "preparing a statement");
}

Statement& Statement::bind(int index, std::string_view text) {
  const int rc = sqlite3_bind_text(stmt_.get(), index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) connection_->fail(rc, "binding a value");
  return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_.get(), index, value);
  if (rc != SQLITE_OK) connection_->fail(rc, "binding a value");
  return *this;
}

Statement& Statement::bind(int index, double value) {
  const int rc = sqlite3_bind_double(stmt_.get(), index, value);
  if (rc != SQLITE_OK) connection_->fail(rc, "binding a value");
  return *this;
}

Statement& Statement::bind_null(int index) {
  const int rc = sqlite3_bind_null(stmt_.get(), index);
  if (rc != SQLITE_OK) connection_->fail(rc, "binding a value");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const int code = sqlite3_extended_errcode(connection_->get());
  sqlite3_reset(stmt_.get());
  connection_->fail(code, "running '" + sql_.substr(0, 40) + (sql_.size() > 40 ? "…'" : "'"));
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_.get());
  sqlite3_clear_bindings(stmt_.get());
}

std::string_view Statement::text(int column) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_.get(), column));
  const int n = sqlite3_column_bytes(stmt_.get(), column);
  return p ? std::string_view(p, static_cast<std::size_t>(n)) : std::string_view();
}

std::int64_t Statement::integer(int column) const { return sqlite3_column_int64(stmt_.get(), column); }

double Statement::real(int column) const { return sqlite3_column_double(stmt_.get(), column); }

bool Statement::is_null(int column) const { return sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL; }

Transaction::Transaction(const Connection& connection) : connection_(connection) {
  // IMMEDIATE takes the write lock now, so a locked file fails before any work is done
  connection_.exec("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (!done_) sqlite3_exec(connection_.get(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  connection_.exec("COMMIT");
  done_ = true;
}

}  // namespace octamp::schemadb
