// Every metric a run records for a method, described once: its name (the
// field of a run.json `methods` entry and of a points.jsonl line; "build.X"
// for a field of its `build` object), what it is, which way is better, how
// it is measured, and what the commands do with it. compare gates and
// reports from it, sweep ranks and correlates by it, tune minimises one of
// it, and scripts/plot_sweep.py labels its axes from the metrics.json a
// sweep or tune folder holds (metricCatalogueJson).
#pragma once

#include <string>
#include <vector>

namespace clusterlab {

// The metric a tune minimises and a sweep ranks its points by, unless told
// otherwise: the modelled AO cost of both levels against flat.
inline constexpr const char* kDefaultRankingMetric = "cost_ratio_ao";

enum class Better
{
  lower,
  higher,
  neither,  // descriptive: no direction
};

enum class Measured
{
  exact,   // from our own float geometry: the same on every CPU
  embree,  // Embree's own counts: depend on the ISA it chose (BVH4 or BVH8)
  timing,  // wall time or throughput on this machine: noisy
};

struct MetricInfo
{
  const char* name;
  const char* label;  // for plots and tables: "cluster boxes pierced per AO ray"
  const char* unit;   // "boxes per ray, exact"
  const char* brief;  // short enough for a sheet's row: "boxes pierced / AO ray"
  Better      better;
  Measured    measured;
  // compare: judged at all, and gated (a regression beyond `tolerance`,
  // relative, fails it) or reported only.
  bool        compared  = false;
  bool        gated     = false;
  double      tolerance = 0.0;
  const char* why       = "";  // compare's one line on it
  // sweep: a --metric to rank points by and a metric correlated with time;
  // tune: an --objective (deterministic: exact or Embree's counts).
  bool ranks     = false;
  bool objective = false;
};

// In the order compare lists them, then the others.
const std::vector<MetricInfo>& metricCatalogue();
const MetricInfo*              findMetric(const std::string& name);

// "lower", "higher", "neither"; "exact", "embree", "timing".
const char* betterName(Better better);
const char* measuredName(Measured measured);

// The catalogue as JSON: {"schema_version": 1, "metrics": [{"name", "label",
// "unit", "brief", "better", "measured", "compared", "gated", "tolerance",
// "ranks", "objective"}, ...]}.
std::string metricCatalogueJson();

// The catalogue as a table for people (`clusterlab metrics`).
std::string metricCatalogueTable();

// Writes metricCatalogueJson() to FOLDER/metrics.json. Throws
// std::runtime_error when it cannot.
void writeMetricCatalogue(const std::string& folder);

}  // namespace clusterlab
