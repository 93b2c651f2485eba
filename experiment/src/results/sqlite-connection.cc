#include "swarmnet/experiment/detail/sqlite-connection.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace swarmnet::results {

SqliteConnection::SqliteConnection(std::string path, Mode mode) : path_(std::move(path)) {
  sqlite3* raw = nullptr;
  const int flags =
      mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  const int rc = sqlite3_open_v2(path_.c_str(), &raw, flags, nullptr);
  db_.reset(raw);  // sqlite3_open_v2 returns a handle even on failure; it must be closed
  if (rc != SQLITE_OK) {
    const std::string msg = raw != nullptr ? sqlite3_errmsg(raw) : sqlite3_errstr(rc);
    throw std::runtime_error(path_ + ": cannot open database: " + msg);
  }
  sqlite3_extended_result_codes(raw, 1);
}

void SqliteConnection::Exec(std::string_view sql) {
  const std::string text(sql);
  char* err = nullptr;
  if (sqlite3_exec(db_.get(), text.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err != nullptr ? err : sqlite3_errmsg(db_.get());
    sqlite3_free(err);
    throw std::runtime_error(path_ + ": " + text.substr(0, 60) + ": " + msg);
  }
}

void SqliteConnection::Fail(std::string_view what) const {
  throw std::runtime_error(path_ + ": " + std::string(what) + ": " + sqlite3_errmsg(db_.get()));
}

SqliteStatement::SqliteStatement(SqliteConnection& db, std::string_view sql) : db_(db), sql_(sql) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db_.Handle(), sql_.data(), static_cast<int>(sql_.size()), &raw, nullptr) !=
      SQLITE_OK)
    db_.Fail("cannot prepare \"" + sql_ + "\"");
  stmt_.reset(raw);
}

SqliteStatement& SqliteStatement::Bind(int index, int64_t value) {
  if (sqlite3_bind_int64(stmt_.get(), index, value) != SQLITE_OK) db_.Fail("bind in " + sql_);
  return *this;
}

SqliteStatement& SqliteStatement::Bind(int index, double value) {
  if (std::isnan(value)) return BindNull(index);
  if (sqlite3_bind_double(stmt_.get(), index, value) != SQLITE_OK) db_.Fail("bind in " + sql_);
  return *this;
}

SqliteStatement& SqliteStatement::Bind(int index, std::string_view value) {
  // SQLITE_TRANSIENT: SQLite copies, so the caller's buffer may go away.
  if (sqlite3_bind_text64(stmt_.get(), index, value.data(), value.size(), SQLITE_TRANSIENT,
                          SQLITE_UTF8) != SQLITE_OK)
    db_.Fail("bind in " + sql_);
  return *this;
}

SqliteStatement& SqliteStatement::BindNull(int index) {
  if (sqlite3_bind_null(stmt_.get(), index) != SQLITE_OK) db_.Fail("bind in " + sql_);
  return *this;
}

SqliteStatement& SqliteStatement::BindColumn(int index, const SqliteStatement& from, int column) {
  if (sqlite3_bind_value(stmt_.get(), index, sqlite3_column_value(from.stmt_.get(), column)) !=
      SQLITE_OK)
    db_.Fail("bind in " + sql_);
  return *this;
}

bool SqliteStatement::Step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.Fail(sql_);
}

void SqliteStatement::Run() {
  if (Step()) throw std::runtime_error(db_.Path() + ": unexpected row from " + sql_);
  Reset();
}

void SqliteStatement::Reset() {
  sqlite3_reset(stmt_.get());
  sqlite3_clear_bindings(stmt_.get());
}

int SqliteStatement::ColumnCount() const { return sqlite3_column_count(stmt_.get()); }

int SqliteStatement::Type(int column) const { return sqlite3_column_type(stmt_.get(), column); }

bool SqliteStatement::IsNull(int column) const {
  return sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL;
}

int64_t SqliteStatement::Int64(int column) const {
  return sqlite3_column_int64(stmt_.get(), column);
}

double SqliteStatement::Real(int column) const {
  if (IsNull(column)) return std::numeric_limits<double>::quiet_NaN();
  return sqlite3_column_double(stmt_.get(), column);
}

std::string SqliteStatement::Text(int column) const {
  const unsigned char* text = sqlite3_column_text(stmt_.get(), column);
  if (text == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(text),
                     static_cast<size_t>(sqlite3_column_bytes(stmt_.get(), column)));
}

SqliteTransaction::SqliteTransaction(SqliteConnection& db) : db_(db) {
  db_.Exec("BEGIN IMMEDIATE");
}

SqliteTransaction::~SqliteTransaction() {
  if (done_) return;
  // A failed ROLLBACK (the connection already rolled back) must not throw
  // from a destructor; the transaction is gone either way.
  sqlite3_exec(db_.Handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void SqliteTransaction::Commit() {
  db_.Exec("COMMIT");
  done_ = true;
}

}  // namespace swarmnet::results
