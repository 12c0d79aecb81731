// `clusterlab compare BASE NEW`: matches the points of two result sets and
// judges each metric of compare_metrics.hpp's table. Exit codes: 0 nothing
// regressed, 1 a gated metric regressed or a BASE point is missing in NEW
// (unless allowMissing), 2 unusable input.
#pragma once

#include "compare/comparison.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace clusterlab {

struct CompareOptions
{
  std::string              base{}, fresh{};
  std::vector<std::string> tolerances{};          // METRIC=VALUE
  std::vector<std::string> gate{};                // the gated metrics that decide; empty: all
  std::string              markdownFile{};        // empty: none
  std::string              jsonFile{};            // empty: none
  bool                     ignoreConfig = false;  // match by scene and method alone
  bool                     allowMissing = false;  // BASE points NEW lacks are listed, not a failure
};

// The whole command: loads, compares, prints the table to `out` and writes
// the files; messages about unusable input go to `err`. Returns the exit code.
int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err);

}  // namespace clusterlab
