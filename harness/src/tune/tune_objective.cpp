#include "tune/tune_objective.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace clusterlab::tune {
namespace {

using Reader = double (*)(const ClusterFigures&);

const std::vector<std::pair<std::string, Reader>>& objectives()
{
  static const std::vector<std::pair<std::string, Reader>> table{
      {"pierced_per_ao_ray", [](const ClusterFigures& c) { return c.piercedPerAoRay; }},
      {"pierced_per_primary_ray", [](const ClusterFigures& c) { return c.piercedPerPrimaryRay; }},
      {"visits_per_ao_ray", [](const ClusterFigures& c) { return c.visitsPerAoRay; }},
      {"visits_per_primary_ray", [](const ClusterFigures& c) { return c.visitsPerPrimaryRay; }},
      {"sah_cost_ratio", [](const ClusterFigures& c) { return c.metrics.sahCostRatio; }},
      {"sa_ratio", [](const ClusterFigures& c) { return c.metrics.basic.saRatio; }},
      {"overlap_ratio", [](const ClusterFigures& c) { return c.metrics.overlapRatio; }},
  };
  return table;
}

}  // namespace

std::string objectiveNames()
{
  std::string names;
  for(const auto& [name, reader] : objectives())
    names += (names.empty() ? "" : ", ") + name;
  return names;
}

bool isObjective(const std::string& name)
{
  for(const auto& [known, reader] : objectives())
    if(known == name)
      return true;
  return false;
}

double objectiveValue(const MethodResult& result, const std::string& name)
{
  if(!result.clusters)
    throw std::runtime_error("--objective " + name + ": " + result.method + " has no clusters to measure");
  for(const auto& [known, reader] : objectives())
    if(known == name)
      return reader(*result.clusters);
  throw std::runtime_error("unknown --objective '" + name + "' (" + objectiveNames() + ")");
}

}  // namespace clusterlab::tune
