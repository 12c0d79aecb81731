// Shows that the TSan run can still see a race in our own code after
// common/tsan_sync.hpp's edges and scripts/tsan.supp's suppressions, and that
// those edges are what makes a correct fork and join come out clean.
//
//   tsan_canary sibling-tasks    two TaskGroup tasks write one int: a race
//   tsan_canary sibling-chunks   two forEachChunk chunks write one int: a race
//   tsan_canary fork-join        tasks read what the spawner wrote and write
//                                their own slots, read after wait(): no race
//
// Each case holds its tasks until all of them have started, so they run on
// different threads (a task that ran on the spawner's own thread would be
// ordered by program order and prove nothing). The hold uses relaxed atomics,
// which give TSan no order. scripts/tsan-tests.sh runs every case and expects
// a report from the first two and none from the third.
#include "../src/parallel.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

namespace {

constexpr int kTasks = 2;

// Waits, without creating order, until `count` tasks have arrived here.
// Returns false after 10 s: the pool then has fewer threads than tasks.
bool holdUntilAllStarted(std::atomic<int>& arrived, int count)
{
  arrived.fetch_add(1, std::memory_order_relaxed);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while(arrived.load(std::memory_order_relaxed) < count)
  {
    if(std::chrono::steady_clock::now() > deadline)
      return false;
    std::this_thread::yield();
  }
  return true;
}

int siblingTasks()
{
  std::atomic<int> arrived{0}, stuck{0};
  int              shared = 0;
  {
    nvcluster::TaskGroup tasks(true);
    for(int t = 0; t < kTasks; ++t)
      tasks.run([&, t] {
        if(!holdUntilAllStarted(arrived, kTasks))
          stuck.store(1, std::memory_order_relaxed);
        shared = t;  // the race
      });
    tasks.wait();
  }
  std::printf("sibling-tasks: shared = %d\n", shared);
  return stuck.load() ? 3 : 0;
}

int siblingChunks()
{
  std::atomic<int> arrived{0}, stuck{0};
  int              shared = 0;
  nvcluster::forEachChunk(true, kTasks, [&](size_t c) {
    if(!holdUntilAllStarted(arrived, kTasks))
      stuck.store(1, std::memory_order_relaxed);
    shared = int(c);  // the race
  });
  std::printf("sibling-chunks: shared = %d\n", shared);
  return stuck.load() ? 3 : 0;
}

int forkJoin()
{
  std::atomic<int> arrived{0}, stuck{0};
  std::vector<int> input(kTasks), output(kTasks, 0);
  for(int t = 0; t < kTasks; ++t)
    input[size_t(t)] = 10 + t;
  {
    nvcluster::TaskGroup tasks(true);
    for(int t = 0; t < kTasks; ++t)
      tasks.run([&, t] {
        if(!holdUntilAllStarted(arrived, kTasks))
          stuck.store(1, std::memory_order_relaxed);
        output[size_t(t)] = input[size_t(t)] * 2;
      });
  }  // the destructor waits
  arrived.store(0, std::memory_order_relaxed);
  nvcluster::forEachChunk(true, kTasks, [&](size_t c) {
    if(!holdUntilAllStarted(arrived, kTasks))
      stuck.store(1, std::memory_order_relaxed);
    output[c] += input[c];
  });
  int sum = 0;
  for(int v : output)
    sum += v;
  std::printf("fork-join: sum = %d (expect %d)\n", sum, 3 * (10 + 11));
  if(sum != 3 * (10 + 11))
    return 1;
  return stuck.load() ? 3 : 0;
}

}  // namespace

int main(int argc, char** argv)
{
  const char* which = argc == 2 ? argv[1] : "";
  int         result;
  if(std::strcmp(which, "sibling-tasks") == 0)
    result = siblingTasks();
  else if(std::strcmp(which, "sibling-chunks") == 0)
    result = siblingChunks();
  else if(std::strcmp(which, "fork-join") == 0)
    result = forkJoin();
  else
  {
    std::fprintf(stderr, "usage: tsan_canary sibling-tasks|sibling-chunks|fork-join\n");
    return 2;
  }
  if(result == 3)
    std::fprintf(stderr, "tsan_canary: the tasks never ran at the same time (fewer than %d threads?)\n", kTasks);
  return result;
}
