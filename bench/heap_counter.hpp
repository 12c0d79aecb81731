// Counts the bytes allocated through operator new, to measure a build's peak
// working set. Linking heap_counter.cpp replaces the global operator new and
// delete of the program.
#pragma once

#include <cstddef>

namespace clusterlab::bench {

size_t heapBytesInUse();
size_t heapPeakBytes();
// Sets the peak to the bytes in use now, so a later peak is measured from here.
void resetHeapPeak();

}  // namespace clusterlab::bench
