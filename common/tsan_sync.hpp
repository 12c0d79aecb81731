// Happens-before edges that ThreadSanitizer cannot see for itself.
//
// TBB comes uninstrumented from Debian: its scheduler hands a task from the
// thread that spawned it to the thread that runs it with atomics inside
// libtbb.so, which TSan never sees. Every read a task makes of what its
// spawner wrote then looks like a race, and so does every read, after the
// wait, of what the task wrote. At each of our own task boundaries we tell
// TSan what TBB guarantees there, and nothing more:
//
//   spawner:  ...writes... copy of the task: release(copy) --spawn-->
//                                  task, on that copy: acquire(copy) ...writes... release(join)
//   waiter:   wait() returns, acquire(join) <-----------------------------------------'
//
// The fork edge is tied to the address of the task object TBB runs (HandedOff
// below), because a task must not read anything, not even its own captures,
// before its acquire. A task acquires only its own copy, never a join, so
// sibling tasks stay unordered and a race between two of them is still
// reported. One thing is lost: TBB recycles task memory without freeing it,
// so a copy made at a recycled address also carries the edges of the earlier
// spawners that used that address, a little more order than TBB promises.
// Outside a TSan build these functions are empty and inline away.
#pragma once

#if defined(__SANITIZE_THREAD__)
#define CLUSTERLAB_TSAN_SYNC 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define CLUSTERLAB_TSAN_SYNC 1
#endif
#endif

#if defined(CLUSTERLAB_TSAN_SYNC)
#include <sanitizer/tsan_interface.h>
#endif

#include <type_traits>
#include <utility>

namespace clusterlab::tsan {

// Everything this thread did so far happens before a later acquire(sync).
inline void release([[maybe_unused]] void* sync) noexcept
{
#if defined(CLUSTERLAB_TSAN_SYNC)
  __tsan_release(sync);
#endif
}

// What every earlier release(sync) saw happens before what this thread does next.
inline void acquire([[maybe_unused]] void* sync) noexcept
{
#if defined(CLUSTERLAB_TSAN_SYNC)
  __tsan_acquire(sync);
#endif
}

// A callable handed to TBB: every copy releases at its own address in the
// thread that makes it (after everything that thread wrote), and a call
// acquires at the address of the copy it runs on before it reads anything,
// then releases at `join` when the callable returns.
//
// Two more edges at that address. A copy acquires at its source first: TBB
// copies a parallel_for body in whichever thread splits the range, which
// need not be the thread that made the source. And TBB recycles task memory
// through its own pool, whose hand-offs TSan cannot see either: a call
// releases at its address when it is done with it, and a new copy acquires
// there before writing anything.
template <class F> class HandedOff
{
public:
  HandedOff(F f, void* join) : m_gate(this), m_f(std::move(f)), m_join(join) { release(this); }
  HandedOff(const HandedOff& other) : m_gate(this), m_f(acquired(other).m_f), m_join(other.m_join) { release(this); }
  HandedOff(HandedOff&& other) noexcept(std::is_nothrow_move_constructible_v<F>)
      : m_gate(this), m_f(std::move(acquired(other).m_f)), m_join(other.m_join)
  {
    release(this);
  }
  HandedOff& operator=(const HandedOff&) = delete;
  HandedOff& operator=(HandedOff&&)      = delete;
  ~HandedOff()                           = default;

  template <class... Args> void operator()(Args&&... args) const
  {
    void* self = const_cast<HandedOff*>(this);
    acquire(self);
    m_f(std::forward<Args>(args)...);
    release(m_join);
    release(self);
  }

private:
  // The first member, so that its acquire comes before any member is written.
  struct Gate
  {
    explicit Gate(void* self) noexcept { acquire(self); }
  };

  template <class H> static H& acquired(H& other)
  {
    acquire(const_cast<std::remove_const_t<H>*>(&other));
    return other;
  }

  [[no_unique_address]] Gate m_gate;
  F                          m_f;
  void*                      m_join;
};

}  // namespace clusterlab::tsan
