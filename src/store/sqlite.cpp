#include "store/sqlite.h"

#include <sqlite3.h>

#include <cstring>

namespace apex::sqlite {

Connection::Connection(const std::string& path, bool read_only, int busy_ms) : path_(path) {
  // SQLITE_OPEN_URI: "file:PATH?mode=ro" and the other URI parameters work in --database; a plain name is a file.
  const int flags = (read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) | SQLITE_OPEN_URI;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string reason = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    if (db_) {
      if (const int e = sqlite3_system_errno(db_)) reason += std::string(" (") + std::strerror(e) + ")";
      sqlite3_close(db_);
      db_ = nullptr;
    }
    throw DatabaseError(path_, reason, rc == SQLITE_BUSY || rc == SQLITE_LOCKED);
  }
  sqlite3_busy_timeout(db_, busy_ms);
}

Connection::~Connection() { sqlite3_close_v2(db_); }

void Connection::fail(int rc, const std::string& what) const {
  const int primary = rc & 0xff;
  std::string reason = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
  if (db_ && (primary == SQLITE_CANTOPEN || primary == SQLITE_IOERR || primary == SQLITE_FULL))
    if (const int e = sqlite3_system_errno(db_)) reason += std::string(" (") + std::strerror(e) + ")";
  if (!what.empty()) reason = what + ": " + reason;
  throw DatabaseError(path_, reason, primary == SQLITE_BUSY || primary == SQLITE_LOCKED);
}

void Connection::exec(const std::string& sql) {
  char* msg = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &msg);
  sqlite3_free(msg);  // the same text as sqlite3_errmsg, which fail() reads
  if (rc != SQLITE_OK) fail(rc);
}

Statement Connection::prepare(const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  const int rc = sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr);
  if (rc != SQLITE_OK) fail(rc);
  return Statement(*this, s);
}

int64_t Connection::last_insert_id() const { return sqlite3_last_insert_rowid(db_); }
int Connection::changes() const { return sqlite3_changes(db_); }
bool Connection::read_only() const { return sqlite3_db_readonly(db_, "main") == 1; }

Statement::~Statement() { sqlite3_finalize(s_); }

Statement& Statement::bind(int i, int64_t v) {
  if (const int rc = sqlite3_bind_int64(s_, i, v); rc != SQLITE_OK) c_->fail(rc);
  return *this;
}
Statement& Statement::bind(int i, double v) {
  if (const int rc = sqlite3_bind_double(s_, i, v); rc != SQLITE_OK) c_->fail(rc);
  return *this;
}
Statement& Statement::bind(int i, const std::string& v) {
  if (const int rc = sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT); rc != SQLITE_OK)
    c_->fail(rc);
  return *this;
}
Statement& Statement::bind(int i, std::optional<double> v) {
  if (v) return bind(i, *v);
  if (const int rc = sqlite3_bind_null(s_, i); rc != SQLITE_OK) c_->fail(rc);
  return *this;
}

Statement& Statement::bind_blob(int i, const std::string& v) {
  if (const int rc = sqlite3_bind_blob(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT); rc != SQLITE_OK)
    c_->fail(rc);
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(s_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3_reset(s_);  // releases the statement's locks; the error stays on the connection for fail()
  c_->fail(rc);
}

void Statement::reset() {
  sqlite3_reset(s_);
  sqlite3_clear_bindings(s_);
}

int64_t Statement::integer(int col) const { return sqlite3_column_int64(s_, col); }
double Statement::real(int col) const { return sqlite3_column_double(s_, col); }
std::optional<double> Statement::maybe_real(int col) const {
  if (sqlite3_column_type(s_, col) == SQLITE_NULL) return std::nullopt;
  return sqlite3_column_double(s_, col);
}
std::string Statement::text(int col) const {
  const unsigned char* t = sqlite3_column_text(s_, col);
  return t ? std::string(reinterpret_cast<const char*>(t), static_cast<size_t>(sqlite3_column_bytes(s_, col))) : "";
}

std::string Statement::blob(int col) const {
  const void* b = sqlite3_column_blob(s_, col);
  return b ? std::string(static_cast<const char*>(b), static_cast<size_t>(sqlite3_column_bytes(s_, col))) : "";
}

Transaction::Transaction(Connection& c) : c_(c) { c_.exec("BEGIN IMMEDIATE"); }
Transaction::~Transaction() {
  if (!open_) return;
  try {
    c_.exec("ROLLBACK");
  } catch (const DatabaseError&) {
    // A failed COMMIT or statement may already have ended the transaction; nothing is left to undo then.
  }
}
void Transaction::commit() {
  c_.exec("COMMIT");
  open_ = false;
}

}  // namespace apex::sqlite
