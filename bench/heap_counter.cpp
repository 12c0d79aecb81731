#include "heap_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<size_t> g_inUse{0};
std::atomic<size_t> g_peak{0};

// Each block carries its size in a 16-byte header (keeping malloc's alignment).
constexpr size_t kHeader = 16;

void* countedAllocate(size_t size)
{
  void* block = std::malloc(size + kHeader);
  if(block == nullptr)
    throw std::bad_alloc();
  *static_cast<size_t*>(block) = size;
  const size_t now             = g_inUse.fetch_add(size, std::memory_order_relaxed) + size;
  size_t       peak            = g_peak.load(std::memory_order_relaxed);
  while(now > peak && !g_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed))
  {
  }
  return static_cast<char*>(block) + kHeader;
}

void countedFree(void* p) noexcept
{
  if(p == nullptr)
    return;
  void* block = static_cast<char*>(p) - kHeader;
  g_inUse.fetch_sub(*static_cast<size_t*>(block), std::memory_order_relaxed);
  std::free(block);
}

}  // namespace

void* operator new(size_t size)
{
  return countedAllocate(size);
}
void* operator new[](size_t size)
{
  return countedAllocate(size);
}
void* operator new(size_t size, const std::nothrow_t&) noexcept
{
  try
  {
    return countedAllocate(size);
  }
  catch(...)
  {
    return nullptr;
  }
}
void operator delete(void* p) noexcept
{
  countedFree(p);
}
void operator delete[](void* p) noexcept
{
  countedFree(p);
}
void operator delete(void* p, size_t) noexcept
{
  countedFree(p);
}
void operator delete[](void* p, size_t) noexcept
{
  countedFree(p);
}

namespace clusterlab::bench {

size_t heapBytesInUse()
{
  return g_inUse.load();
}
size_t heapPeakBytes()
{
  return g_peak.load();
}
void resetHeapPeak()
{
  g_peak.store(g_inUse.load());
}

}  // namespace clusterlab::bench
