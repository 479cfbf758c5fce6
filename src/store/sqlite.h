// A thin RAII layer over the SQLite C API for the store: one connection, prepared statements with bound values,
// and a transaction that rolls back unless committed. Every failure throws DatabaseError naming the file and
// SQLite's reason. Only src/store includes <sqlite3.h> (tests/check_fences.sh).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "store/database_error.h"

struct sqlite3;
struct sqlite3_stmt;

namespace apex::sqlite {

class Statement;

class Connection {
 public:
  /// Opens `path` (a file name, or an SQLite URI "file:...?mode=ro"). `read_only`: never writes, never creates.
  /// Waits up to `busy_ms` for another connection's lock before a statement gives up with "database is locked".
  Connection(const std::string& path, bool read_only, int busy_ms);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  void exec(const std::string& sql);  ///< one or more statements without results
  Statement prepare(const std::string& sql);
  int64_t last_insert_id() const;
  int changes() const;  ///< rows the last INSERT, UPDATE or DELETE changed
  bool read_only() const;              ///< opened, or fell back to, read-only (a file the process cannot write)
  const std::string& path() const { return path_; }
  /// Throws DatabaseError{path, SQLite's message for rc (and the system error, when there is one): what}.
  [[noreturn]] void fail(int rc, const std::string& what = "") const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

class Statement {
 public:
  Statement(Connection& c, sqlite3_stmt* s) : c_(&c), s_(s) {}
  ~Statement();
  Statement(Statement&& o) noexcept : c_(o.c_), s_(o.s_) { o.s_ = nullptr; }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based, like SQLite's.
  Statement& bind(int i, int64_t v);
  Statement& bind(int i, int v) { return bind(i, static_cast<int64_t>(v)); }
  Statement& bind(int i, double v);
  Statement& bind(int i, const std::string& v);
  Statement& bind(int i, std::optional<double> v);
  Statement& bind_blob(int i, const std::string& bytes);
  /// Runs to the next row: true with a row to read, false when done.
  bool step();
  /// Runs a statement that returns no rows.
  void run() {
    while (step()) {
    }
  }
  void reset();

  // Columns are 0-based, like SQLite's.
  int64_t integer(int col) const;
  double real(int col) const;
  std::optional<double> maybe_real(int col) const;  ///< nullopt for NULL
  std::string text(int col) const;                  ///< "" for NULL
  std::string blob(int col) const;                  ///< the bytes; "" for NULL

 private:
  Connection* c_;
  sqlite3_stmt* s_;
};

/// BEGIN IMMEDIATE (the write lock taken up front, so a busy database fails here, before any work) ... COMMIT;
/// rolled back when destroyed uncommitted (an exception on the way).
class Transaction {
 public:
  explicit Transaction(Connection& c);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Connection& c_;
  bool open_ = true;
};

}  // namespace apex::sqlite
