// Two result sets matched point by point, each metric judged against its
// rule (compare_metrics.hpp): the comparison itself, which the command
// (compare.hpp) runs and compare_report.hpp writes.
#pragma once

#include "compare/compare_input.hpp"
#include "compare/compare_metrics.hpp"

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
  // A BASE point NEW lacks fails the comparison unless a subset was meant
  // (--allow-missing): a regression must not pass by dropping its point or
  // changing its config so that it no longer matches.
  bool missingAllowed = false;

  bool regressed() const { return !changes.empty() && changes.front().regressed; }
  bool missingFails() const { return !missingAllowed && !onlyInBase.empty(); }
  bool failed() const { return regressed() || missingFails(); }
};

// `withConfig` false matches points by scene and method alone (two knob
// settings of one method); each side must then hold one config per pair.
// Points are matched through a hash table of their keys: the time grows
// with the number of points. Throws std::runtime_error for unusable input:
// two points of one side with one key, a gated metric outside its domain
// (negative, not finite, or a fraction above 1) on either side, or null in
// BASE.
Comparison compareSets(const PointSet& base, const PointSet& fresh, const std::map<std::string, double>& tolerances,
                       bool withConfig = true);

// Why `value` cannot be a value of the gated metric `rule`, or nothing.
std::optional<std::string> outsideDomain(const MetricRule& rule, double value);

}  // namespace clusterlab
