// One fuzz case: bytes -> a config, items (boxes, centroids, possibly hostile),
// segments, connections and output capacities, then every entry point of the
// C API. Whatever the bytes, the calls must return a code without crashing,
// hanging or writing out of bounds, and a successful build must satisfy the
// guarantees (checked here with plain aborts, so the fuzzer sees them).
#pragma once

#include <cstddef>
#include <cstdint>

namespace nvcluster::fuzz {

// Returns whether the build succeeded (so callers can check coverage).
bool fuzzOne(const uint8_t* data, size_t size);

}  // namespace nvcluster::fuzz
