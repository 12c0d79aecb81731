// The one place a run's options are checked, before any expensive work:
// every range, the combinations that exclude each other, the files named,
// and whether the run fits in memory.
#pragma once

#include "measure/run_options.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// The estimate for `triangles` and the options' image, AO samples and views.
uint64_t estimatedRunBytes(uint64_t triangles, const RunOptions& options);
// The machine's physical memory (sysconf), 0 if unknown.
uint64_t physicalMemoryBytes();
// Throws when the estimate exceeds `physicalBytes` (0: unknown, no check)
// unless options.ignoreMemoryEstimate; the message gives the estimate.
void checkMemoryEstimate(uint64_t triangles, const RunOptions& options, uint64_t physicalBytes);

// Checks the options; throws std::runtime_error with a one-line reason.
// Returns the methods the run measures, in order (--clusters means "file"),
// and the warnings of options that are accepted but do nothing.
// Also checks, before any expensive step, that the --clusters file is a
// readable .clu file and that a built-in scene of options.triangles fits in
// memory (a glTF scene is checked by prepareScene, once its size is known).
struct CheckedOptions
{
  std::vector<const ClusteringMethod*> methods;
  std::vector<std::string>             warnings;  // for the command layer to print
};
CheckedOptions validateOptions(const RunOptions& options);

}  // namespace clusterlab
