#include "sweep/sweep_summary.hpp"

#include "base/rank_correlation.hpp"
#include "base/spread.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace clusterlab {
namespace {

using nlohmann::json;

// Two-level time per ray over flat's: the inverse of the throughput ratio
// (the median of the repeats' ratios).
double timeRatio(const json& record, const char* ratioKey)
{
  const double ratio = metricOf(record, ratioKey);
  return ratio > 0 ? 1.0 / ratio : std::nan("");
}

// The pairs where both are finite.
std::pair<std::vector<double>, std::vector<double>> finitePairs(const std::vector<double>& x,
                                                                const std::vector<double>& y)
{
  std::vector<double> a, b;
  for(size_t k = 0; k < x.size(); ++k)
    if(std::isfinite(x[k]) && std::isfinite(y[k]))
      a.push_back(x[k]), b.push_back(y[k]);
  return {a, b};
}

// {rho, p, n} over the finite pairs, null below kMinCorrelationPoints or
// when undefined (a constant side).
json rhoWithP(const std::vector<double>& x, const std::vector<double>& y)
{
  const auto [a, b] = finitePairs(x, y);
  if(a.size() < kMinCorrelationPoints)
    return nullptr;
  const std::optional<double> r = spearman(a, b), p = spearmanPermutationP(a, b);
  return r && p ? json{{"rho", *r}, {"p", *p}, {"n", a.size()}} : json(nullptr);
}

// The two halves of a record's repeats (even and odd repeats), as time
// ratios: their medians. NaN with fewer than two repeats.
std::pair<double, double> halves(const json& record, const char* ratioKey)
{
  const double nan = std::nan("");
  if(!record.contains("spread") || !record["spread"].contains(ratioKey))
    return {nan, nan};
  const json& samples = record["spread"][ratioKey]["samples"];
  if(!samples.is_array() || samples.size() < 2)
    return {nan, nan};
  std::vector<double> even, odd;
  for(size_t k = 0; k < samples.size(); ++k)
    (k % 2 ? odd : even).push_back(samples[k].is_number() ? samples[k].get<double>() : nan);
  const double e = spreadOf(even).median, o = spreadOf(odd).median;
  return {e > 0 ? 1.0 / e : nan, o > 0 ? 1.0 / o : nan};
}

// The test-retest of a time ratio across the points: split-half rho and
// the ceiling it puts on any correlation with it (rank_correlation.hpp).
json noiseOf(const std::vector<const json*>& points, const char* ratioKey)
{
  std::vector<double> first, second;
  for(const json* r : points)
  {
    const auto [a, b] = halves(*r, ratioKey);
    first.push_back(a), second.push_back(b);
  }
  const auto [a, b] = finitePairs(first, second);
  if(a.size() < kMinCorrelationPoints)
    return nullptr;
  const std::optional<double> r = spearman(a, b);
  return r ? json{{"split_half_rho", *r}, {"ceiling", noiseCeiling(*r)}, {"n", a.size()}} : json(nullptr);
}

// The groups correlations are computed within: one scene, one method, one
// environment (a merged sweep's shards may have been measured on different
// machines; merge tags their records).
std::string groupKey(const json& r)
{
  return r["scene"].get<std::string>() + "\n" + r.value("method", std::string()) + "\n" +
         (r.contains("environment_key") && r["environment_key"].is_string() ? r["environment_key"].get<std::string>()
                                                                            : std::string());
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
  std::vector<std::string> groups;
  for(const json& r : records)
    if(r.contains("cluster_count") && r["cluster_count"].is_number() &&
       std::find(groups.begin(), groups.end(), groupKey(r)) == groups.end())
      groups.push_back(groupKey(r));
  json summary = json::array();
  for(const std::string& group : groups)
  {
    std::vector<const json*> points;
    for(const json& r : records)
      if(r.contains("cluster_count") && r["cluster_count"].is_number() && groupKey(r) == group)
        points.push_back(&r);
    const json& first = *points.front();
    json entry{{"scene", first["scene"]}, {"method", first.value("method", std::string())}, {"points", points.size()}};
    if(first.contains("environment_key"))
      entry["environment"] = first["environment_key"];
    if(points.size() < kMinCorrelationPoints)
    {
      entry["note"] = "fewer than " + std::to_string(kMinCorrelationPoints) + " points: no correlation";
      summary.push_back(entry);
      continue;
    }
    std::vector<double> primary, ao;
    for(const json* r : points)
    {
      primary.push_back(timeRatio(*r, "primary_ratio"));
      ao.push_back(timeRatio(*r, "ao_ratio"));
    }
    json metrics = json::object();
    for(const MetricInfo* m : sweepMetrics())
    {
      if(m->better == Better::neither)
        continue;  // a count with no direction (clusters) is no cost to trust
      std::vector<double> values;
      for(const json* r : points)
        values.push_back(metricOf(*r, m->name));
      metrics[m->name] = {{"primary_time_ratio", rhoWithP(values, primary)}, {"ao_time_ratio", rhoWithP(values, ao)}};
    }
    entry["noise"]   = {{"primary_time_ratio", noiseOf(points, "primary_ratio")},
                        {"ao_time_ratio", noiseOf(points, "ao_ratio")}};
    entry["metrics"] = metrics;
    summary.push_back(entry);
  }
  return summary;
}

namespace {

std::string rhoCell(const json& value)
{
  char text[48];
  if(value.is_object())
    std::snprintf(text, sizeof(text), "%+.3f (p %.3f)", value["rho"].get<double>(), value["p"].get<double>());
  else
    std::snprintf(text, sizeof(text), "-");
  return text;
}

std::string noiseText(const json& noise)
{
  char text[96];
  if(!noise.is_object())
    return "unknown (needs --repeat 2 or more)";
  std::snprintf(text, sizeof(text), "split-half rho %+.3f, ceiling %.3f", noise["split_half_rho"].get<double>(),
                noise["ceiling"].get<double>());
  return text;
}

}  // namespace

namespace {

// A rho is credible when its permutation p is below 0.05 and it does not
// exceed the noise ceiling: no metric can follow the clock better than the
// clock follows itself, so a rho above the ceiling is chance.
constexpr double kCredibleP = 0.05;

bool aboveCeiling(const json& value, const json& noise)
{
  return value.is_object() && noise.is_object() && value["rho"].get<double>() > noise["ceiling"].get<double>();
}

bool credible(const json& value, const json& noise)
{
  return value.is_object() && noise.is_object() && value["p"].get<double>() < kCredibleP &&
         value["rho"].get<double>() > 0 && !aboveCeiling(value, noise);
}

double rhoOr(const json& value, double otherwise)
{
  return value.is_object() ? value["rho"].get<double>() : otherwise;
}

// One ray kind's verdict: the metric that follows its clock best, and
// whether any does credibly.
std::string verdictOf(const json& metrics, const char* ratioKey, const json& noise)
{
  std::string best;
  double      bestRho = -2.0;
  for(auto it = metrics.begin(); it != metrics.end(); ++it)
    if(credible(it.value()[ratioKey], noise) && rhoOr(it.value()[ratioKey], -2.0) > bestRho)
      best = it.key(), bestRho = rhoOr(it.value()[ratioKey], -2.0);
  char text[192];
  if(!noise.is_object())
    std::snprintf(text, sizeof(text), "no verdict (the noise ceiling needs --repeat 2 or more)");
  else if(best.empty())
    std::snprintf(text, sizeof(text), "no metric follows the clock credibly (ceiling %.3f)",
                  noise["ceiling"].get<double>());
  else
    std::snprintf(text, sizeof(text), "%s follows the clock best (%+.3f, ceiling %.3f)", best.c_str(), bestRho,
                  noise["ceiling"].get<double>());
  return text;
}

}  // namespace

std::string correlationTable(const json& summary)
{
  std::string table;
  char        line[320];
  for(const json& g : summary)
  {
    const std::string where = g["scene"].get<std::string>() + ", " + g["method"].get<std::string>() +
                              (g.contains("environment") ? ", " + g["environment"].get<std::string>() : "");
    if(g.contains("note"))
    {
      std::snprintf(line, sizeof(line), "rank correlation, %s, %zu point(s): none printed (%s)\n", where.c_str(),
                    g["points"].get<size_t>(), g["note"].get<std::string>().c_str());
      table += line;
      continue;
    }
    const json& primaryNoise = g["noise"]["primary_time_ratio"];
    const json& aoNoise      = g["noise"]["ao_time_ratio"];
    std::snprintf(line, sizeof(line),
                  "rank correlation (Spearman, permutation p) with the median two-level/flat time ratio, %s, "
                  "%zu points, by AO rho:\n  %-36s %19s %19s\n",
                  where.c_str(), g["points"].get<size_t>(), "metric", "primary", "AO");
    table += line;
    // Rows by AO rho, highest first; metrics with the same two values are
    // one row (they rank the points alike).
    std::vector<std::pair<std::string, const json*>> rows;
    for(auto it = g["metrics"].begin(); it != g["metrics"].end(); ++it)
    {
      bool merged = false;
      for(auto& [names, value] : rows)
        if((*value)["primary_time_ratio"] == it.value()["primary_time_ratio"] &&
           (*value)["ao_time_ratio"] == it.value()["ao_time_ratio"])
        {
          names += ", " + it.key();
          merged = true;
          break;
        }
      if(!merged)
        rows.emplace_back(it.key(), &it.value());
    }
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
      return rhoOr((*a.second)["ao_time_ratio"], -2.0) > rhoOr((*b.second)["ao_time_ratio"], -2.0);
    });
    bool flagged = false;
    for(const auto& [names, value] : rows)
    {
      const auto cell = [&](const json& v, const json& noise) {
        const bool above = aboveCeiling(v, noise);
        flagged          = flagged || above;
        return rhoCell(v) + (above ? "!" : " ");
      };
      std::snprintf(line, sizeof(line), "  %-36s %19s %19s\n", names.c_str(),
                    cell((*value)["primary_time_ratio"], primaryNoise).c_str(),
                    cell((*value)["ao_time_ratio"], aoNoise).c_str());
      table += line;
    }
    table += "  noise: primary " + noiseText(primaryNoise) + "; AO " + noiseText(aoNoise) + "\n";
    if(flagged)
      table += "  !: above the noise ceiling, not credible (no metric can follow the clock better than the clock "
               "follows itself)\n";
    table += "  verdict: primary: " + verdictOf(g["metrics"], "primary_time_ratio", primaryNoise) +
             "; AO: " + verdictOf(g["metrics"], "ao_time_ratio", aoNoise) + "\n";
  }
  return table;
}

}  // namespace clusterlab
