// Two result sets matched point by point, each metric judged against its
// rule (compare_metrics.hpp): the comparison itself, which the command
// (compare.hpp) runs and compare_report.hpp writes.
#pragma once

#include "compare/compare_input.hpp"

#include <map>
#include <optional>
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
  // A timed figure's range over its repeats (points' `spread`), when the
  // side was measured more than once.
  std::optional<std::pair<double, double>> baseRange{}, freshRange{};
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

}  // namespace clusterlab
