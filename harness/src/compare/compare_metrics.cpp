#include "compare/compare_metrics.hpp"

#include "base/metric_catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>

namespace clusterlab {

const std::vector<MetricRule>& compareMetrics()
{
  // The catalogue's compared metrics, in its order; "worse" is the other
  // way from "better".
  static const std::vector<MetricRule> rules = [] {
    std::vector<MetricRule> list;
    for(const MetricInfo& m : metricCatalogue())
      if(m.compared)
        list.push_back({m.name, m.gated,
                        m.better == Better::lower    ? Worse::higher
                        : m.better == Better::higher ? Worse::lower
                                                     : Worse::none,
                        m.tolerance, m.why, std::string_view(m.unit).rfind("fraction", 0) == 0});
    return list;
  }();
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

std::map<std::string, double> gatedBy(std::map<std::string, double> tolerances, const std::vector<std::string>& gate)
{
  if(gate.empty())
    return tolerances;
  std::map<std::string, double> chosen;
  for(const std::string& list : gate)
    for(size_t start = 0; start <= list.size();)
    {
      const size_t      comma = std::min(list.find(',', start), list.size());
      const std::string name  = list.substr(start, comma - start);
      start                   = comma + 1;
      const MetricRule* rule  = findRule(name);
      if(!rule || !rule->gated)
        throw std::invalid_argument("--gate '" + name + "': not a gated metric (see --help)");
      chosen[name] = tolerances.at(name);
    }
  return chosen;
}

}  // namespace clusterlab
