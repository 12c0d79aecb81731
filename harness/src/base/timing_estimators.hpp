// Estimators of a two-level/flat throughput ratio from timed repeats, side
// by side, so the one whose answer agrees with itself on a busy machine can
// be the default (doc/run.md, "Timing estimators").
//
// Each repeat traces every view with flat and with the two-level structure
// back to back (measure/timing_protocol.hpp). On a 2-core machine, any
// preemption of either worker lands whole in the wall-clock time of that
// pass, so the ratio of one repeat can be off by the length of a time
// slice. The estimators differ in what they let such a slice touch:
//
//   wall_median  per repeat (rays / wall s) of two-level over flat, the
//                median over repeats: a slice moves one repeat's ratio.
//   cpu_median   the same with the sum over tiles of the CPU seconds of the
//                thread that ran each tile (CLOCK_THREAD_CPUTIME_ID): time a
//                thread waited is left out, its cache misses are not.
//   wall_min     each side's fastest repeat, their ratio: a slice must hit
//                every repeat of a side to move it.
//   tile_min     per tile, its fastest repeat; the sums of those over tiles,
//                their ratio: a slice must hit the same tile in every repeat.
//
// Throughput ratio = (two-level rays / two-level seconds) / (flat rays /
// flat seconds); higher is faster. Intervals: for the medians the range of
// the repeats' ratios; for the minima the range of the estimate with each
// repeat left out in turn (a jackknife: how much one repeat moves it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// One structure's timed repeats of one kind of ray (primary or AO).
struct TimedPasses
{
  std::vector<double>              rays;         // per repeat
  std::vector<double>              wallSeconds;  // per repeat: the pass over every view
  std::vector<std::vector<double>> tileWall;     // per repeat, per tile of every view in order
  std::vector<std::vector<double>> tileCpu;      // the same tiles' thread CPU seconds

  size_t repeats() const { return rays.size(); }
};

struct RatioEstimate
{
  double ratio = 1.0, low = 1.0, high = 1.0;
};

enum class TimingEstimator
{
  wallMedian,
  cpuMedian,
  wallMin,
  tileMin,
};
inline constexpr TimingEstimator kTimingEstimators[] = {TimingEstimator::wallMedian, TimingEstimator::cpuMedian,
                                                        TimingEstimator::wallMin, TimingEstimator::tileMin};
// The estimator whose ratios a run reports (primary_ratio, ao_ratio) and
// whose interval its verdicts read: the one whose ratios agreed best with
// themselves over two identical sweeps, quiet and beside
// scripts/background-load.sh (doc/run.md, "Timing estimators").
inline constexpr TimingEstimator kDefaultTimingEstimator = TimingEstimator::tileMin;
// "wall_median", "cpu_median", "wall_min", "tile_min": the names run.json uses.
const char* estimatorName(TimingEstimator estimator);
// What it takes and what its interval is, in a few words (summary.txt).
const char* estimatorSummary(TimingEstimator estimator);

// The estimate of two-level against flat. Both sides need the same number
// of repeats, at least one; the tile estimators also need the same tiles in
// every repeat (else they give the wall_median estimate). Throws
// std::invalid_argument on sides of different repeat counts.
RatioEstimate estimateRatio(TimingEstimator estimator, const TimedPasses& flat, const TimedPasses& twoLevel);

// Whether the estimate's interval lies within `share` of its ratio on each
// side (ratio - low and high - ratio both <= share * ratio): the stopping
// rule of --repeat-until. False with fewer than 3 repeats, whose interval
// (a range, or a jackknife of 1 or 2) says too little.
bool intervalWithin(TimingEstimator estimator, const TimedPasses& flat, const TimedPasses& twoLevel, double share);

// Sum over tiles of each tile's smallest time over `repeats` (all the same size).
double sumOfTileMinima(const std::vector<std::vector<double>>& repeats);

}  // namespace clusterlab
