// `clusterlab compare BASE NEW`: matches the points of two result sets and
// judges each metric of compare_metrics.hpp's table. Exit codes: 0 nothing
// regressed, 1 a gated metric regressed, 2 unusable input.
#pragma once

#include "compare_input.hpp"

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace clusterlab {

// One metric of one matched point whose value differs (or regressed).
struct MetricChange
{
  std::string           point;   // ComparePoint::key() as matched
  std::string           metric;  // the field's name
  std::optional<double> base, fresh;
  double                relative  = 0.0;  // (fresh - base) / |base|; +-inf from 0
  bool                  gated     = false;
  bool                  regressed = false;
  double                tolerance = 0.0;  // gated metrics only
};

struct Comparison
{
  size_t                    matched = 0;
  std::vector<MetricChange> changes;  // regressions first, then gated, then reported
  std::vector<std::string>  onlyInBase, onlyInNew;
  std::vector<std::string>  notes;  // matched points measured under different conditions

  bool regressed() const { return !changes.empty() && changes.front().regressed; }
};

// `withConfig` false matches points by scene and method alone (two knob
// settings of one method); each side must then hold one config per pair.
Comparison compareSets(const PointSet& base, const PointSet& fresh, const std::map<std::string, double>& tolerances,
                       bool withConfig = true);

struct CompareOptions
{
  std::string              base, fresh;
  std::vector<std::string> tolerances;            // METRIC=VALUE
  std::string              markdownFile;          // empty: none
  std::string              jsonFile;              // empty: NEW/compare.json if NEW is a folder, else none
  bool                     ignoreConfig = false;  // match by scene and method alone
};

// The whole command: loads, compares, prints the table to `out` and writes
// the files; messages about unusable input go to `err`. Returns the exit code.
int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err);

}  // namespace clusterlab
