#include "compare/comparison.hpp"

#include "base/float_text.hpp"

#include "compare/compare_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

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
                                  const std::map<std::string, double>& tolerances, const std::string& key)
{
  MetricChange change{key, rule.name, numberField(base.fields, rule.name), numberField(fresh.fields, rule.name)};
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

// Each point's key, made once (configText is not free at 70,000 points).
std::vector<std::string> keysOf(const PointSet& set, bool withConfig)
{
  std::vector<std::string> keys;
  keys.reserve(set.points.size());
  for(const ComparePoint& point : set.points)
    keys.push_back(point.key(withConfig));
  return keys;
}

// The index of each key; throws when two points of one side would match the
// same point.
std::unordered_map<std::string, size_t> indexByKey(const PointSet& set, const std::vector<std::string>& keys)
{
  std::unordered_map<std::string, size_t> index;
  index.reserve(keys.size());
  for(size_t k = 0; k < keys.size(); ++k)
    if(!index.emplace(keys[k], k).second)
      throw std::runtime_error(set.points[k].origin + ": a second point " + keys[k] + " on the same side");
  return index;
}

// Throws for a gated metric that no measurement could give: a gate that read
// it would judge nonsense (a negative pierced count "improves" forever).
void checkDomain(const ComparePoint& point, const char* side)
{
  for(const MetricRule& rule : compareMetrics())
  {
    if(!rule.gated || !point.fields.contains(rule.name))
      continue;
    const nlohmann::json& value = point.fields[rule.name];
    if(value.is_null() && std::string(side) == "BASE")
      throw std::runtime_error(point.origin + ": " + rule.name +
                               " is null in BASE, so nothing can be judged against it");
    if(!value.is_number())
      continue;  // NEW lost it: judged as a regression
    if(const std::optional<std::string> why = outsideDomain(rule, value.get<double>()))
      throw std::runtime_error(point.origin + ": " + rule.name + " " + *why + " (" + side + ")");
  }
}

int changeRank(const MetricChange& c)
{
  return c.regressed ? 0 : c.gated ? 1 : 2;
}

}  // namespace

std::optional<std::string> outsideDomain(const MetricRule& rule, double value)
{
  if(!std::isfinite(value))
    return "is not a finite number";
  if(value < 0.0)
    return "is negative (" + shortestFloatText(value) + "), which no measurement gives";
  if(rule.fraction && value > 1.0)
    return "is " + shortestFloatText(value) + ", above 1, but it is a fraction";
  return std::nullopt;
}

Comparison compareSets(const PointSet& base, const PointSet& fresh, const std::map<std::string, double>& tolerances,
                       bool withConfig)
{
  const std::vector<std::string> baseKeys = keysOf(base, withConfig), freshKeys = keysOf(fresh, withConfig);
  const std::unordered_map<std::string, size_t> baseIndex  = indexByKey(base, baseKeys);
  const std::unordered_map<std::string, size_t> freshIndex = indexByKey(fresh, freshKeys);
  for(const ComparePoint& b : base.points)
    checkDomain(b, "BASE");
  for(const ComparePoint& f : fresh.points)
    checkDomain(f, "NEW");
  Comparison result;
  for(size_t k = 0; k < base.points.size(); ++k)
  {
    const ComparePoint& b     = base.points[k];
    const std::string&  key   = baseKeys[k];
    const auto          found = freshIndex.find(key);
    if(found == freshIndex.end())
    {
      result.onlyInBase.push_back(key);
      continue;
    }
    const ComparePoint& match = fresh.points[found->second];
    ++result.matched;
    if(!withConfig && b.config != match.config)
      result.notes.push_back(key + ": BASE " + configText(b.config) + "; NEW " + configText(match.config));
    if(!b.conditions.is_null() && !match.conditions.is_null() && b.conditions != match.conditions)
      result.notes.push_back(key + ": measured differently, BASE " + b.conditions.dump() + ", NEW " +
                             match.conditions.dump());
    for(const MetricRule& rule : compareMetrics())
      if(std::optional<MetricChange> change = judge(rule, b, match, tolerances, key))
        result.changes.push_back(*change);
  }
  for(size_t k = 0; k < fresh.points.size(); ++k)
    if(!baseIndex.count(freshKeys[k]))
      result.onlyInNew.push_back(freshKeys[k]);
  std::stable_sort(result.changes.begin(), result.changes.end(),
                   [](const MetricChange& a, const MetricChange& b) { return changeRank(a) < changeRank(b); });
  return result;
}

}  // namespace clusterlab
