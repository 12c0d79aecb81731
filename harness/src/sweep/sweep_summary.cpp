#include "sweep/sweep_summary.hpp"

#include "base/rank_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace clusterlab {
namespace {

using nlohmann::json;

// Two-level time per ray over flat's: the inverse of the throughput ratio.
double timeRatio(const json& record, const char* flatKey, const char* twoLevelKey)
{
  const double flat = metricOf(record, flatKey), twoLevel = metricOf(record, twoLevelKey);
  return flat > 0 && twoLevel > 0 ? flat / twoLevel : std::nan("");
}

// rho over the pairs where both are finite.
json rho(const std::vector<double>& x, const std::vector<double>& y)
{
  std::vector<double> a, b;
  for(size_t k = 0; k < x.size(); ++k)
    if(std::isfinite(x[k]) && std::isfinite(y[k]))
      a.push_back(x[k]), b.push_back(y[k]);
  const std::optional<double> r = spearman(a, b);
  return r ? json(*r) : json(nullptr);
}

std::string cell(const json& value)
{
  char text[32];
  if(value.is_number())
    std::snprintf(text, sizeof(text), "%+.3f", value.get<double>());
  else
    std::snprintf(text, sizeof(text), "-");
  return text;
}

}  // namespace

const std::vector<const MetricInfo*>& sweepMetrics()
{
  static const std::vector<const MetricInfo*> ranking = [] {
    std::vector<const MetricInfo*> list;
    for(const MetricInfo& m : metricCatalogue())
      if(m.ranks)
        list.push_back(&m);
    return list;
  }();
  return ranking;
}

const MetricInfo* findSweepMetric(const std::string& name)
{
  for(const MetricInfo* m : sweepMetrics())
    if(name == m->name)
      return m;
  return nullptr;
}

std::string sweepMetricNames()
{
  std::string names;
  for(const MetricInfo* m : sweepMetrics())
    names += (names.empty() ? "" : ", ") + std::string(m->name);
  return names;
}

double metricOf(const json& record, const std::string& metric)
{
  if(!record.contains(metric) || !record[metric].is_number())
    return std::nan("");
  return record[metric].get<double>();
}

json correlationSummary(const std::vector<json>& records)
{
  std::vector<std::string> scenes;
  for(const json& r : records)
    if(std::find(scenes.begin(), scenes.end(), r["scene"].get<std::string>()) == scenes.end())
      scenes.push_back(r["scene"].get<std::string>());
  json summary = json::array();
  for(const std::string& scene : scenes)
  {
    std::vector<const json*> points;
    for(const json& r : records)
      if(r["scene"] == scene && r.contains("cluster_count") && r["cluster_count"].is_number())
        points.push_back(&r);
    std::vector<double> primary, ao;
    for(const json* r : points)
    {
      primary.push_back(timeRatio(*r, "primary_mrays_flat", "primary_mrays_two_level"));
      ao.push_back(timeRatio(*r, "ao_mrays_flat", "ao_mrays_two_level"));
    }
    json metrics = json::object();
    for(const MetricInfo* m : sweepMetrics())
    {
      if(m->better == Better::neither)
        continue;  // a count with no direction (clusters) is no cost to trust
      std::vector<double> values;
      for(const json* r : points)
        values.push_back(metricOf(*r, m->name));
      metrics[m->name] = {{"primary_time_ratio", rho(values, primary)}, {"ao_time_ratio", rho(values, ao)}};
    }
    summary.push_back({{"scene", scene}, {"points", points.size()}, {"metrics", metrics}});
  }
  return summary;
}

std::string correlationTable(const json& summary)
{
  std::string table;
  char        line[256];
  for(const json& scene : summary)
  {
    std::snprintf(line, sizeof(line),
                  "rank correlation (Spearman) with the two-level/flat time ratio, %s, %zu points:\n  %-24s %8s %8s\n",
                  scene["scene"].get<std::string>().c_str(), scene["points"].get<size_t>(), "metric", "primary", "AO");
    table += line;
    for(auto it = scene["metrics"].begin(); it != scene["metrics"].end(); ++it)
    {
      std::snprintf(line, sizeof(line), "  %-24s %8s %8s\n", it.key().c_str(),
                    cell(it.value()["primary_time_ratio"]).c_str(), cell(it.value()["ao_time_ratio"]).c_str());
      table += line;
    }
  }
  return table;
}

}  // namespace clusterlab
