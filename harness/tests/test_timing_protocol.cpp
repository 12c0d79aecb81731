// The timing protocol (measure/timing_protocol.hpp), the spread its figures
// are reported with (base/spread.hpp) and the machine-load record
// (base/machine_load.hpp). No timing is asserted: the order of the traces is
// recorded, and the statistics are checked on numbers worked out by hand.
#include "base/cpu_pin.hpp"
#include "base/machine_load.hpp"
#include "base/spread.hpp"
#include "base/thread_limit.hpp"
#include "base/timing_estimators.hpp"
#include "measure/stages.hpp"
#include "measure/timing_protocol.hpp"
#include "report/model_check.hpp"
#include "test_support.hpp"
#include "trace/embree_device.hpp"
#include "trace/rays.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using namespace clusterlab;

TEST(TimingProtocol, FlatAndTheMethodAlternateWhoGoesFirst)
{
  EXPECT_EQ(traceOrder(2, 0), (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(traceOrder(2, 1), (std::vector<uint32_t>{1, 0}));
  EXPECT_EQ(traceOrder(2, 2), (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(traceOrder(3, 1), (std::vector<uint32_t>{1, 2, 0}));  // a rotation, whatever the count
  EXPECT_EQ(traceOrder(3, 2), (std::vector<uint32_t>{2, 0, 1}));

  std::vector<std::pair<uint32_t, uint32_t>> traced;  // (target, repeat) in the order traced
  forEachTimedTrace(2, 3, [&](uint32_t target, uint32_t repeat) { traced.emplace_back(target, repeat); });
  const std::vector<std::pair<uint32_t, uint32_t>> expected{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 2}, {1, 2}};
  EXPECT_EQ(traced, expected);
}

TEST(Spread, QuartilesInterpolateBetweenOrderStatistics)
{
  // Sorted 1 2 3 4: positions 0..3; the median at 1.5 (2.5), q1 at 0.75
  // (1 + 0.75 * 1), q3 at 2.25 (3 + 0.25 * 1).
  const Spread s = spreadOf({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.iqr(), 1.5);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  // An odd count: the middle one; 0.7 0.9 10 (an outlier moves the max, not the median).
  const Spread odd = spreadOf({10.0, 0.7, 0.9});
  EXPECT_DOUBLE_EQ(odd.median, 0.9);
  EXPECT_DOUBLE_EQ(odd.q1, 0.8);  // position 0.5
  const Spread one = spreadOf({5.0});
  EXPECT_EQ(one.n, 1u);
  EXPECT_DOUBLE_EQ(one.median, 5.0);
  EXPECT_DOUBLE_EQ(one.iqr(), 0.0);
  EXPECT_EQ(spreadOf({}).n, 0u);
}

TEST(MachineLoad, ReadsTheKernelsFiguresAndWarnsWhenBusy)
{
  const MachineLoad load =
      parseLoad("1.52 0.40 0.30 1/100 123\n", "some avg10=12.50 avg60=3.00 avg300=1.00 total=99\nfull avg10=0.00\n");
  EXPECT_DOUBLE_EQ(load.loadAverage1, 1.52);
  EXPECT_DOUBLE_EQ(load.cpuPressure10, 12.5);
  const MachineLoad none = parseLoad("", "");
  EXPECT_LT(none.loadAverage1, 0.0);
  EXPECT_LT(none.cpuPressure10, 0.0);

  // 2 cores: a run of 2 threads beside a load of 1.52 is 1.02 cores short.
  EXPECT_TRUE(busyMachineWarning(load, 2, 2));
  EXPECT_FALSE(busyMachineWarning(load, 1, 4));                  // 2.52 <= 4.5
  EXPECT_FALSE(busyMachineWarning(parseLoad("0.3", ""), 2, 2));  // 2.3 <= 2.5
  EXPECT_FALSE(busyMachineWarning(none, 2, 2));                  // unknown: no claim
  EXPECT_NE(busyMachineWarning(load, 2, 2)->find("1.52"), std::string::npos);

  // Measured busy CPUs before the run outrank the load average: a job that
  // ended a few seconds ago still weighs on the 1-minute average.
  MachineLoad justEnded   = load;  // load average 1.52
  justEnded.otherBusyCpus = 0.05;
  EXPECT_FALSE(busyMachineWarning(justEnded, 2, 2));  // 2.05 <= 2.5
  MachineLoad otherJob   = parseLoad("0.1", "");
  otherJob.otherBusyCpus = 0.9;
  ASSERT_TRUE(busyMachineWarning(otherJob, 2, 2));  // 2.9 > 2.5
  EXPECT_NE(busyMachineWarning(otherJob, 2, 2)->find("other processes kept 0.90 CPU(s) busy"), std::string::npos);
}

TEST(MachineLoad, BusyCpusFromTwoReadingsOfProcStat)
{
  // user nice system idle iowait irq softirq steal: total 1000, busy 1000 - 700 - 50 = 250.
  const CpuTimes a = parseCpuTimes("cpu  100 0 100 700 50 25 25 0 0 0\ncpu0 1 2 3\n");
  EXPECT_EQ(a.total, 1000u);
  EXPECT_EQ(a.busy, 250u);
  // 200 more ticks on 2 CPUs, 50 of them busy: a quarter of the time, half a CPU.
  const CpuTimes b = parseCpuTimes("cpu  130 0 120 850 50 25 25 0 0 0\n");
  EXPECT_EQ(b.total, 1200u);
  EXPECT_DOUBLE_EQ(busyCpusBetween(a, b, 2), 0.5);
  EXPECT_LT(busyCpusBetween(a, a, 2), 0.0);  // no time passed
  EXPECT_LT(busyCpusBetween(parseCpuTimes(""), b, 2), 0.0);
  EXPECT_EQ(parseCpuTimes("intr 1 2 3").total, 0u);
  // This machine: a reading over the idle window gives a figure within [0, cores].
  const MachineLoad now = loadBeforeRun();
  if(now.otherBusyCpus >= 0.0)
  {
    EXPECT_LE(now.otherBusyCpus, double(std::thread::hardware_concurrency()) + 1e-9);
  }
}

TEST(CpuPin, ParsesListsAndRanges)
{
  EXPECT_EQ(parseCpuList("0"), (std::vector<int>{0}));
  EXPECT_EQ(parseCpuList("3,0-1,1"), (std::vector<int>{0, 1, 3}));  // sorted, once each
  EXPECT_EQ(parseCpuList("2-4"), (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(cpuListText({0, 2, 3}), "0,2,3");
  for(const char* bad : {"", ",", "a", "1,", "-1", "3-1", "1-", "0x1", "1.5", "99999", "1024"})
    EXPECT_THROW(parseCpuList(bad), std::runtime_error) << "'" << bad << "'";
}

TEST(CpuPin, PinsWhileItLivesAndRestores)
{
  const std::string before = allowedCpus();
  if(before.empty())
    GTEST_SKIP() << "this system does not report the CPUs a thread may use";
  const std::vector<int> allowed = parseCpuList(before);
  {
    const CpuPin pin({allowed.back()});
    EXPECT_EQ(allowedCpus(), std::to_string(allowed.back()));
  }
  EXPECT_EQ(allowedCpus(), before);
  {
    const CpuPin none({});  // no pin: nothing changes
    EXPECT_EQ(allowedCpus(), before);
  }
  // A CPU this process may not use is refused with the reason, and nothing changes.
  if(allowed.back() < kMaxPinCpu)
  {
    EXPECT_THROW(CpuPin({kMaxPinCpu}), std::runtime_error);
    EXPECT_EQ(allowedCpus(), before);
    // Beside a usable one too: the kernel would take the set and drop the
    // unusable CPU in silence (`--pin 0,7` ran on CPU 0 alone).
    try
    {
      const CpuPin mixed({allowed.front(), kMaxPinCpu});
      ADD_FAILURE() << "--pin " << allowed.front() << "," << kMaxPinCpu << " was accepted";
    }
    catch(const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find("CPU(s) " + std::to_string(kMaxPinCpu) + " are not ones"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(allowedCpus(), before);
  }
}

TEST(TimingProtocol, EveryRepeatIsTimedAndTheCountsAreMadeOnce)
{
  RunOptions o    = test::smallRun("city", 8000, 48, 2);
  o.trace.threads = 2;
  test::MeasuredScene measured(o);

  o.repeats                = 1;
  const MethodResult once  = measured.measure(o);
  o.repeats                = 4;
  const MethodResult  four = measured.measure(o);
  const TimedSamples& t    = four.timing;
  for(const auto* samples : {&t.clusteringSeconds, &t.primaryMraysFlat, &t.aoMraysFlat, &t.primaryMraysTwoLevel,
                             &t.aoMraysTwoLevel, &t.primaryRatio, &t.aoRatio})
    EXPECT_EQ(samples->size(), 4u);
  EXPECT_EQ(once.timing.primaryRatio.size(), 1u);
  // Each repeat's ratio is taken within its repeat; the reported figure is
  // the default estimator's over the repeats' passes.
  for(size_t r = 0; r < 4; ++r)
  {
    EXPECT_DOUBLE_EQ(t.primaryRatio[r], t.primaryMraysTwoLevel[r] / t.primaryMraysFlat[r]);
    EXPECT_DOUBLE_EQ(t.aoRatio[r], t.aoMraysTwoLevel[r] / t.aoMraysFlat[r]);
  }
  EXPECT_DOUBLE_EQ(four.primaryRatio(), estimateRatio(kDefaultTimingEstimator, t.primaryFlat, t.primaryTwoLevel).ratio);
  EXPECT_DOUBLE_EQ(four.aoRatio(), estimateRatio(kDefaultTimingEstimator, t.aoFlat, t.aoTwoLevel).ratio);
  EXPECT_EQ(t.primaryFlat.repeats(), 4u);
  EXPECT_EQ(t.aoTwoLevel.repeats(), 4u);
  EXPECT_DOUBLE_EQ(four.clusters->clusteringSeconds, spreadOf(t.clusteringSeconds).median);
  // The deterministic counts do not depend on the repeats.
  EXPECT_EQ(once.clusters->piercedPerPrimaryRay, four.clusters->piercedPerPrimaryRay);
  EXPECT_EQ(once.clusters->piercedPerAoRay, four.clusters->piercedPerAoRay);
  EXPECT_EQ(once.clusters->visitsPerAoRay, four.clusters->visitsPerAoRay);
  EXPECT_EQ(once.twoLevel.meanAo(), four.twoLevel.meanAo());
  // Flat against itself has no samples and a ratio of 1.
  const MethodResult flatItself = measured.measure(o, "flat");
  EXPECT_TRUE(flatItself.timing.primaryRatio.empty());
  EXPECT_EQ(flatItself.primaryRatio(), 1.0);

  // --repeat-until: with no time left after the first repeat (seconds 0) it
  // stops at --repeat; with an interval no clock can reach, at its cap.
  o.repeats       = 2;
  o.repeatUntil   = 1e-9;
  o.maxRepeats    = 50;
  o.repeatSeconds = 0;
  EXPECT_EQ(measured.measure(o).timing.primaryRatio.size(), 2u);
  o.maxRepeats              = 5;
  o.repeatSeconds           = 1e6;
  const MethodResult capped = measured.measure(o);
  EXPECT_EQ(capped.timing.primaryRatio.size(), 5u);
  EXPECT_EQ(capped.timing.primaryTwoLevel.repeats(), 5u);
  EXPECT_EQ(capped.clusters->piercedPerAoRay, once.clusters->piercedPerAoRay);
}

// The estimators (base/timing_estimators.hpp) on synthetic repeats: 4 tiles,
// 100 rays each side; flat's tiles take 1 s, two-level's 2 s (ratio 0.5).
static TimedPasses passes(std::vector<std::vector<double>> tiles)
{
  TimedPasses p;
  for(const std::vector<double>& r : tiles)
  {
    double wall = 0;
    for(double t : r)
      wall += t;
    p.rays.push_back(100);
    p.wallSeconds.push_back(wall / 2);  // two workers
    p.tileWall.push_back(r);
    p.tileCpu.push_back(r);
  }
  return p;
}

TEST(TimingEstimators, APreemptedTileDoesNotMoveTheTileMinimum)
{
  const TimedPasses flat     = passes({{1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}});
  TimedPasses       twoLevel = passes({{2, 2, 2, 2}, {2, 2, 2, 2}, {2, 2, 2, 2}});
  for(TimingEstimator e : kTimingEstimators)
    EXPECT_DOUBLE_EQ(estimateRatio(e, flat, twoLevel).ratio, 0.5) << estimatorName(e);

  // Two-level's repeats 1 and 2 each have one tile preempted for 4 s (in its
  // wall time, not its CPU time): their passes take 6 s, not 4. By hand:
  // the repeats' ratios are (100/4)/(100/2) = 0.5, then 1/3 and 1/3, so
  // wall_median is 1/3; every tile still has a 2 s repeat, so tile_min is
  // 0.5, with any one repeat left out too.
  twoLevel          = passes({{2, 2, 2, 2}, {2, 2, 6, 2}, {2, 6, 2, 2}});
  twoLevel.tileCpu  = {{2, 2, 2, 2}, {2, 2, 2, 2}, {2, 2, 2, 2}};
  const auto median = estimateRatio(TimingEstimator::wallMedian, flat, twoLevel);
  EXPECT_DOUBLE_EQ(median.ratio, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(median.low, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(median.high, 0.5);
  const auto tile = estimateRatio(TimingEstimator::tileMin, flat, twoLevel);
  EXPECT_DOUBLE_EQ(tile.ratio, 0.5);
  EXPECT_DOUBLE_EQ(tile.low, 0.5);  // leaving any one repeat out, each tile still has a 2
  EXPECT_DOUBLE_EQ(tile.high, 0.5);
  EXPECT_DOUBLE_EQ(estimateRatio(TimingEstimator::cpuMedian, flat, twoLevel).ratio, 0.5);
  // wall_min: two-level's fastest repeat is repeat 0 (4 s), flat's 2 s.
  EXPECT_DOUBLE_EQ(estimateRatio(TimingEstimator::wallMin, flat, twoLevel).ratio, 0.5);
  // Leaving repeat 0 out, two-level's fastest is 6 s: 1/3.
  EXPECT_DOUBLE_EQ(estimateRatio(TimingEstimator::wallMin, flat, twoLevel).low, 1.0 / 3.0);

  EXPECT_DOUBLE_EQ(sumOfTileMinima({{3, 1, 2}, {1, 4, 2}, {2, 2, 5}}), 1 + 1 + 2);
  EXPECT_DOUBLE_EQ(sumOfTileMinima({}), 0.0);
  EXPECT_THROW(estimateRatio(TimingEstimator::tileMin, flat, passes({{2, 2, 2, 2}})), std::invalid_argument);
  // Without tiles (pixel times, packets of the counting structure), the tile
  // estimators fall back to the wall-clock median.
  TimedPasses noTiles = twoLevel;
  noTiles.tileWall.clear(), noTiles.tileCpu.clear();
  EXPECT_DOUBLE_EQ(estimateRatio(TimingEstimator::tileMin, flat, noTiles).ratio, median.ratio);
}

// --repeat-until's rule (intervalWithin): a narrow interval stops the
// repeats, a wide one and fewer than 3 repeats do not; the loop stops after
// the whole repeat that satisfies it, or at its cap.
TEST(TimingEstimators, RepeatUntilStopsOnANarrowInterval)
{
  const TimingEstimator tile = TimingEstimator::tileMin;
  const TimedPasses     flat = passes({{1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}});
  EXPECT_TRUE(intervalWithin(tile, flat, passes({{2, 2, 2, 2}, {2, 2, 2, 2}, {2, 2, 2, 2}}), 0.01));
  EXPECT_FALSE(intervalWithin(tile, passes({{1, 1, 1, 1}, {1, 1, 1, 1}}), passes({{2, 2, 2, 2}, {2, 2, 2, 2}}), 0.5));
  // Tile 0 of two-level ran in 1.6 s in one repeat only: tile_min sums
  // 7.6 s, ratio 4 / 7.6 = 0.526; without that repeat 8 s, 0.5. The
  // interval reaches 5% below the ratio: not within 1%, within 10%.
  const TimedPasses once = passes({{2, 2, 2, 2}, {1.6, 2, 2, 2}, {2, 2, 2, 2}});
  EXPECT_NEAR(estimateRatio(tile, flat, once).ratio, 4 / 7.6, 1e-12);
  EXPECT_FALSE(intervalWithin(tile, flat, once, 0.01));
  EXPECT_TRUE(intervalWithin(tile, flat, once, 0.1));

  std::vector<std::pair<uint32_t, uint32_t>> traced;
  const auto record = [&](uint32_t target, uint32_t r) { traced.push_back({target, r}); };
  EXPECT_EQ(forEachTimedTraceUntil(2, 10, record, [](uint32_t made) { return made == 4; }), 4u);
  ASSERT_EQ(traced.size(), 8u);
  EXPECT_EQ(traced[6], (std::pair<uint32_t, uint32_t>{1, 3}));  // repeat 3: two-level first
  traced.clear();
  EXPECT_EQ(forEachTimedTraceUntil(2, 5, record, [](uint32_t) { return false; }), 5u);
  EXPECT_EQ(traced.size(), 10u);
}

// The CPU-time clock leaves out a sleep; the wall clock does not.
TEST(TimingEstimators, ThreadCpuTimeLeavesOutASleep)
{
  const double wall0 = steadySeconds(), cpu0 = threadCpuSeconds();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const double wall = steadySeconds() - wall0, cpu = threadCpuSeconds() - cpu0;
  EXPECT_GE(wall, 0.049);
  EXPECT_LT(cpu, 0.5 * wall);
}

// The model against the clock (report/model_check.hpp) on synthetic
// methods: a disagreement when the intervals separate in the wrong order,
// none when they overlap or agree.
TEST(ModelCheck, DisagreesOnlyWhenTheIntervalsSeparateTheWrongWay)
{
  // a is modelled cheaper than b (1.5 < 1.9) but measured slower: a's
  // fastest (0.82) is below b's slowest (1.02).
  const ModelAndClock a{"a", 1.5, {0.81, 0.80, 0.82}}, b{"b", 1.9, {1.04, 1.02, 1.05}};
  const auto          found = disagreements({a, b});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].cheaper.method, "a");
  EXPECT_EQ(found[0].dearer.method, "b");
  const std::string line = disagreementLine("AO", found);
  EXPECT_NE(line.find("model and clock disagree on AO rays: a is modelled cheaper than b"), std::string::npos) << line;
  // Overlapping intervals: the clock cannot tell them apart.
  EXPECT_TRUE(disagreements({a, {"b", 1.9, {0.9, 0.81, 1.0}}}).empty());
  // The same order on both: agreement.
  EXPECT_TRUE(disagreements({{"a", 1.5, {1.04, 1.02, 1.05}}, {"b", 1.9, {0.81, 0.80, 0.82}}}).empty());
  EXPECT_EQ(disagreementLine("AO", {}), "");
  // Several pairs: the line names the first and counts the rest.
  const ModelAndClock c{"c", 2.5, {1.3, 1.2, 1.4}};
  EXPECT_EQ(disagreements({a, b, c}).size(), 3u);  // a < b, a < c, b < c
  EXPECT_NE(disagreementLine("primary", disagreements({a, b, c})).find("and 2 more pair(s)"), std::string::npos);
}
