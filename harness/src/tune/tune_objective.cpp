#include "tune/tune_objective.hpp"

#include "base/metric_catalogue.hpp"
#include "report/run_report.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <utility>
#include <vector>

namespace clusterlab::tune {

std::string objectiveNames()
{
  std::string names;
  for(const MetricInfo& m : metricCatalogue())
    if(m.objective)
      names += (names.empty() ? "" : ", ") + std::string(m.name);
  return names;
}

bool isObjective(const std::string& name)
{
  const MetricInfo* m = findMetric(name);
  return m != nullptr && m->objective;
}

double objectiveValue(const MethodResult& result, const FlatFigures& flat, const std::string& name)
{
  if(!result.clusters)
    throw std::runtime_error("--objective " + name + ": " + result.method + " has no clusters to measure");
  if(!isObjective(name))
    throw std::runtime_error("unknown --objective '" + name + "' (" + objectiveNames() + ")");
  // The value run.json records for it: the report's field, not a copy here.
  const nlohmann::json record = methodRecordJson(result, flat);
  return record.at(name).get<double>();
}

}  // namespace clusterlab::tune
