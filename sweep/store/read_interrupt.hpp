// A long read stops on Ctrl-C: while SQLite works on a read-only connection (a runaway
// `query`, an analysis over a large store), SIGINT and SIGTERM call sqlite3_interrupt, so the
// statement fails at once with SQLITE_INTERRUPT, and the command ends by the usual path with
// 128 + the signal. A signal that comes while no read is under way does what it did before
// (the previous handler, or the default action), so a command is never left deaf to Ctrl-C.
// A `query` of `WITH RECURSIVE c(x) ...` once ignored two SIGINTs for seven minutes.
#pragma once

#include <chrono>

struct sqlite3;

namespace sandpile::store {

// Called by open_store_read_only and by the connection's close; installs the handlers on
// first use. At most a few connections are open at once; beyond the table's size a
// connection is simply not interruptible.
void make_interruptible(sqlite3* db);
void forget_interruptible(sqlite3* db);

// Brackets sqlite3_step, so the handler knows whether SQLite is at work on an interruptible
// connection (steps of other connections, the scheduler's writer, are not counted).
class ReadInProgress {
 public:
  explicit ReadInProgress(sqlite3* db);
  ~ReadInProgress();
  ReadInProgress(const ReadInProgress&) = delete;
  ReadInProgress& operator=(const ReadInProgress&) = delete;

 private:
  bool counted_ = false;
};

// The signal that interrupted a read (SIGINT, SIGTERM), or 0.
int read_interrupted_by();

// Interrupts every statement of `db` once `timeout` has passed, until destroyed
// (`query --timeout`); timed_out() says whether it did.
class ReadDeadline {
 public:
  ReadDeadline(sqlite3* db, std::chrono::milliseconds timeout);
  ~ReadDeadline();
  ReadDeadline(const ReadDeadline&) = delete;
  ReadDeadline& operator=(const ReadDeadline&) = delete;
  bool timed_out() const;

 private:
  struct Watch;
  Watch* watch_;
};

}  // namespace sandpile::store
