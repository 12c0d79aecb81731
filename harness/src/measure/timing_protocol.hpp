// How a run times its traces. One timed pass is noise on a shared machine
// (a single run's two-level/flat ratio was seen at 0.20 where reruns gave
// 0.73 to 0.76), so every method is timed `repeats` times, and in each
// repeat the flat reference and the method's two-level structure trace
// every view back to back:
//
//   repeat 0: flat, two-level      repeat 1: two-level, flat
//   repeat 2: flat, two-level      ...
//
// The order rotates (target i of repeat r is (i + r) mod k), so a drift of
// the machine (a turbo budget running out, another job starting) falls on
// both alike, and each repeat's ratio is taken from its own two passes
// before the repeats are summarised (base/spread.hpp). The deterministic
// counts (hits, visits, pierced boxes, traversal costs) are made once,
// from the first repeat's hits, never per repeat.
//
// Pairing each method with flat, rather than all methods in one rotation,
// keeps one clustering's structures in memory at a time, which is what lets
// a sweep and a tune time each point the same way as a run.
#pragma once

#include <cstdint>
#include <vector>

namespace clusterlab {

// The targets of repeat `repeat`, in the order they are traced.
std::vector<uint32_t> traceOrder(uint32_t targets, uint32_t repeat);

// Calls trace(target, repeat) for every target of repeats 0, 1, ... in the
// protocol's order, until `maxRepeats` repeats are made or, after a whole
// repeat r, enough(r + 1) says so (--repeat-until): the only loop that
// decides the order. Returns the repeats made.
template <class Trace, class Enough>
uint32_t forEachTimedTraceUntil(uint32_t targets, uint32_t maxRepeats, Trace&& trace, Enough&& enough)
{
  for(uint32_t r = 0; r < maxRepeats; ++r)
  {
    for(uint32_t target : traceOrder(targets, r))
      trace(target, r);
    if(enough(r + 1))
      return r + 1;
  }
  return maxRepeats;
}

// Exactly `repeats` repeats.
template <class Trace> void forEachTimedTrace(uint32_t targets, uint32_t repeats, Trace&& trace)
{
  forEachTimedTraceUntil(targets, repeats, trace, [](uint32_t) { return false; });
}

}  // namespace clusterlab
