#include "compare/compare_metrics.hpp"

#include <cmath>
#include <stdexcept>

namespace clusterlab {

const std::vector<MetricRule>& compareMetrics()
{
  // Geometry figures are exact functions of the clusters: 1e-6 only absorbs
  // printing and summation order. The pierced counts can move by ~4e-5
  // relative between ISAs on a rare pixel (doc/run.md, "Two kinds of cluster
  // visits"), and hit agreement by one pixel in the same case.
  static const std::vector<MetricRule> rules{
      {"fill", true, Worse::lower, 1e-6, "mean triangles per cluster / maximum"},
      {"sa_ratio", true, Worse::higher, 1e-6, "cluster box areas / scene box area"},
      {"overlap_ratio", true, Worse::higher, 1e-6, "pairwise box intersections / scene box area"},
      {"sah_cost_ratio", true, Worse::higher, 1e-6, "two-level / flat SAH cost"},
      {"pierced_per_primary_ray", true, Worse::higher, 1e-4, "exact cluster boxes pierced per primary ray"},
      {"pierced_per_ao_ray", true, Worse::higher, 1e-4, "exact cluster boxes pierced per AO ray"},
      {"hit_agreement", true, Worse::lower, 5e-4, "fraction of pixels where two-level hits what flat hits"},
      {"cluster_count", false, Worse::none, 0.0, "more clusters is not by itself worse: fill and costs judge it"},
      {"visits_per_primary_ray", false, Worse::higher, 0.0, "Embree's visits: depend on the CPU's ISA"},
      {"visits_per_ao_ray", false, Worse::higher, 0.0, "Embree's visits: depend on the CPU's ISA"},
      {"clustering_seconds", false, Worse::higher, 0.0, "timing"},
      {"primary_mrays_two_level", false, Worse::lower, 0.0, "timing"},
      {"ao_mrays_two_level", false, Worse::lower, 0.0, "timing"},
      {"primary_ratio", false, Worse::lower, 0.0, "timing: two-level / flat primary throughput"},
      {"ao_ratio", false, Worse::lower, 0.0, "timing: two-level / flat AO throughput"},
  };
  return rules;
}

namespace {

const MetricRule* findRule(const std::string& name)
{
  for(const MetricRule& rule : compareMetrics())
    if(name == rule.name)
      return &rule;
  return nullptr;
}

}  // namespace

std::map<std::string, double> tolerancesWith(const std::vector<std::string>& overrides)
{
  std::map<std::string, double> tolerances;
  for(const MetricRule& rule : compareMetrics())
    if(rule.gated)
      tolerances[rule.name] = rule.tolerance;
  for(const std::string& text : overrides)
  {
    const size_t      equals = text.find('=');
    const std::string name   = text.substr(0, equals);
    const MetricRule* rule   = findRule(name);
    if(equals == std::string::npos || !rule || !rule->gated)
      throw std::invalid_argument("--tolerance '" + text + "': expected GATED_METRIC=VALUE (see --help)");
    size_t used  = 0;
    double value = -1.0;
    try
    {
      value = std::stod(text.substr(equals + 1), &used);
    }
    catch(const std::exception&)
    {
    }
    if(used != text.size() - equals - 1 || !std::isfinite(value) || value < 0.0)
      throw std::invalid_argument("--tolerance '" + text + "': VALUE must be a relative tolerance >= 0");
    tolerances[name] = value;
  }
  return tolerances;
}

}  // namespace clusterlab
