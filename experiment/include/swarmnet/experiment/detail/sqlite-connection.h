// A thin RAII layer over the SQLite3 C API: the connection, prepared
// statements and transactions own their handles, and every failure throws
// std::runtime_error naming the database file and SQLite's message. Nothing
// here knows the results schema.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace swarmnet::results {

class SqliteConnection {
 public:
  enum class Mode { kReadWriteCreate, kReadOnly };
  // Opens the database file (kReadWriteCreate: creating it if absent;
  // kReadOnly: never writes it, fails if it does not exist); throws if it
  // cannot.
  explicit SqliteConnection(std::string path, Mode mode = Mode::kReadWriteCreate);

  const std::string& Path() const { return path_; }
  sqlite3* Handle() const { return db_.get(); }

  // Runs one or more SQL statements that return no rows needed by the caller.
  void Exec(std::string_view sql);
  // Throws "<path>: <what>: <sqlite message>".
  [[noreturn]] void Fail(std::string_view what) const;

 private:
  struct Closer {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
  };
  std::string path_;
  std::unique_ptr<sqlite3, Closer> db_;
};

// A prepared statement; reusable after Reset(). Bind indexes are 1-based,
// column indexes 0-based (as in the C API).
class SqliteStatement {
 public:
  SqliteStatement(SqliteConnection& db, std::string_view sql);

  SqliteStatement& Bind(int index, int64_t value);
  SqliteStatement& Bind(int index, double value);  // NaN binds NULL
  SqliteStatement& Bind(int index, std::string_view value);
  SqliteStatement& BindNull(int index);
  // Binds column `column` of `from`'s current row as it is (type and value),
  // whatever its type: for copying rows between databases.
  SqliteStatement& BindColumn(int index, const SqliteStatement& from, int column);

  // Advances; true while a row is available, false when done.
  bool Step();
  // Step() for a statement that must finish without rows (INSERT, ...).
  void Run();
  void Reset();  // clears bindings too

  int ColumnCount() const;
  int Type(
      int column) const;  // SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_BLOB, SQLITE_NULL
  bool IsNull(int column) const;
  int64_t Int64(int column) const;
  double Real(int column) const;  // NULL reads as NaN
  std::string Text(int column) const;

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
  };
  SqliteConnection& db_;
  std::string sql_;
  std::unique_ptr<sqlite3_stmt, Finalizer> stmt_;
};

// BEGIN IMMEDIATE on construction (takes the write lock up front, so a busy
// database waits in the busy handler instead of failing at the first write);
// ROLLBACK on destruction unless Commit() ran, so an exception anywhere in
// between leaves the database as it was.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteConnection& db);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  void Commit();

 private:
  SqliteConnection& db_;
  bool done_ = false;
};

}  // namespace swarmnet::results
