#include "compare/comparison.hpp"

#include "base/float_text.hpp"

#include "compare/compare_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>

namespace clusterlab {
namespace {

std::optional<double> numberField(const nlohmann::json& fields, const char* name)
{
  if(!fields.contains(name) || !fields[name].is_number())
    return std::nullopt;
  return fields[name].get<double>();
}

double relativeChange(double base, double fresh)
{
  if(base == fresh)
    return 0.0;
  if(base == 0.0)
    return fresh > 0.0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  return (fresh - base) / std::fabs(base);
}

// min and max of a timed figure's repeats, when there were several.
std::optional<std::pair<double, double>> rangeOf(const nlohmann::json& fields, const std::string& metric)
{
  if(!fields.contains("spread") || !fields["spread"].is_object() || !fields["spread"].contains(metric))
    return std::nullopt;
  const nlohmann::json& s = fields["spread"][metric];
  if(!s.is_object() || !s.contains("n") || !s["n"].is_number() || s["n"].get<double>() < 2 || !s.contains("min") ||
     !s.contains("max") || !s["min"].is_number() || !s["max"].is_number())
    return std::nullopt;
  return std::pair{s["min"].get<double>(), s["max"].get<double>()};
}

// The change of one metric, or nothing when the values are the same.
std::optional<MetricChange> judge(const MetricRule& rule, const ComparePoint& base, const ComparePoint& fresh,
                                  const std::map<std::string, double>& tolerances, bool withConfig)
{
  MetricChange change{base.key(withConfig), rule.name, numberField(base.fields, rule.name),
                      numberField(fresh.fields, rule.name)};
  // A gated metric decides unless --gate chose others: then it is reported.
  change.gated = rule.gated && tolerances.count(rule.name) > 0;
  if(change.gated)
    change.tolerance = tolerances.at(rule.name);
  if(!change.base)
    return change.fresh ? std::optional<MetricChange>(change) : std::nullopt;
  if(!change.fresh)  // a gated figure that NEW lost is a regression
  {
    change.regressed = change.gated;
    return change;
  }
  change.baseRange  = rangeOf(base.fields, rule.name);
  change.freshRange = rangeOf(fresh.fields, rule.name);
  change.relative   = relativeChange(*change.base, *change.fresh);
  if(change.relative == 0.0)
    return std::nullopt;
  const double worse = rule.worse == Worse::higher ? change.relative : -change.relative;
  change.regressed   = change.gated && worse > change.tolerance;
  return change;
}

// Throws when two points of one side would match the same point.
void checkUnique(const PointSet& set, bool withConfig)
{
  std::set<std::string> keys;
  for(const ComparePoint& point : set.points)
    if(!keys.insert(point.key(withConfig)).second)
      throw std::runtime_error(point.origin + ": a second point " + point.key(withConfig) + " on the same side");
}

int changeRank(const MetricChange& c)
{
  return c.regressed ? 0 : c.gated ? 1 : 2;
}

}  // namespace

Comparison compareSets(const PointSet& base, const PointSet& fresh, const std::map<std::string, double>& tolerances,
                       bool withConfig)
{
  checkUnique(base, withConfig);
  checkUnique(fresh, withConfig);
  Comparison result;
  for(const ComparePoint& b : base.points)
  {
    const auto match = std::find_if(fresh.points.begin(), fresh.points.end(),
                                    [&](const ComparePoint& f) { return f.key(withConfig) == b.key(withConfig); });
    if(match == fresh.points.end())
    {
      result.onlyInBase.push_back(b.key(withConfig));
      continue;
    }
    ++result.matched;
    if(!withConfig && b.config != match->config)
      result.notes.push_back(b.key(false) + ": BASE " + configText(b.config) + "; NEW " + configText(match->config));
    if(!b.conditions.is_null() && !match->conditions.is_null() && b.conditions != match->conditions)
      result.notes.push_back(b.key(withConfig) + ": measured differently, BASE " + b.conditions.dump() + ", NEW " +
                             match->conditions.dump());
    for(const MetricRule& rule : compareMetrics())
      if(std::optional<MetricChange> change = judge(rule, b, *match, tolerances, withConfig))
        result.changes.push_back(*change);
  }
  for(const ComparePoint& f : fresh.points)
    if(std::none_of(base.points.begin(), base.points.end(),
                    [&](const ComparePoint& b) { return b.key(withConfig) == f.key(withConfig); }))
      result.onlyInNew.push_back(f.key(withConfig));
  std::stable_sort(result.changes.begin(), result.changes.end(),
                   [](const MetricChange& a, const MetricChange& b) { return changeRank(a) < changeRank(b); });
  return result;
}

}  // namespace clusterlab
