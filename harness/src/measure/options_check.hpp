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
// Returns the methods the run measures, in order,
// and the warnings of options that are accepted but do nothing.
// Also checks, before any expensive step, that the --clusters file is a
// readable .clu file and that a built-in scene of options.triangles fits in
// memory (a glTF scene is checked by prepareScene, once its size is known).
struct CheckedOptions
{
  std::vector<const ClusteringMethod*> methods;   // --method's, then "file" once per --clusters
  std::vector<std::string>             warnings;  // for the command layer to print
};
CheckedOptions validateOptions(const RunOptions& options);

// --clusters' text: NAME=FILE when it has an "=" after a name of letters,
// digits, '_', '-' and '.' (a path with an "=" needs a name before it), else
// FILE, named "file" (what runs recorded before names). The name is checked
// by validateOptions: 1 to 64 of those characters, not a method's name, and
// each once.
NamedClusters parseNamedClusters(const std::string& text);

}  // namespace clusterlab
