// Ctrl-C (SIGINT) and SIGTERM during a run: the handler only records the
// signal; the run checks the record at safe points (between stages, views
// and methods, never inside Embree or TBB work) and unwinds, so that every
// destructor runs and the temporary results folder is removed.
#pragma once

#include <stdexcept>
#include <string>

namespace clusterlab {

// Thrown at a safe point after SIGINT or SIGTERM; signal() is the signal.
class Interrupted : public std::runtime_error
{
public:
  explicit Interrupted(int signal);
  // The same signal with what the interrupted work kept (a sweep's points).
  Interrupted(int signal, const std::string& message);
  int signal() const { return m_signal; }

private:
  int m_signal;
};

// Catches SIGINT and SIGTERM while it lives and restores the previous
// handlers after. A second signal of the same kind is not caught (the
// handler resets itself): it ends the process at once, the way out of a long
// step that has no safe point. The record is cleared when the guard ends.
class InterruptGuard
{
public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&)            = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// Throws Interrupted when a signal arrived since the guard was made.
void checkInterrupt();

// Records `signal` as a handler would: for tests.
void raiseInterruptFlag(int signal);

}  // namespace clusterlab
