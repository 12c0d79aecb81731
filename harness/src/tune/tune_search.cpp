#include "tune/tune_search.hpp"

#include <algorithm>
#include <cmath>

namespace clusterlab::tune {

double roundToStep(double value, double step)
{
  return step > 0 ? std::round(value / step) * step : value;
}

bool beats(const Evaluation& a, const std::vector<Trial>& trials, size_t best)
{
  if(!a.feasible)
    return false;
  if(best == kNone)
    return true;
  const double incumbent = trials[best].evaluation.value;
  return a.value < incumbent - kTieTolerance * std::fabs(incumbent);
}

std::vector<Point> coarseGrid(const std::vector<Knob>& knobs)
{
  Point start;
  for(const Knob& k : knobs)
    start.push_back(roundToStep(k.start, k.step));
  std::vector<Point>               grid{start};
  std::vector<std::vector<double>> axes;
  for(size_t i = 0; i < knobs.size(); ++i)
  {
    std::set<double> values{start[i]};
    for(double v : knobs[i].coarse)
      values.insert(roundToStep(std::clamp(v, knobs[i].lo, knobs[i].hi), knobs[i].step));
    axes.emplace_back(values.begin(), values.end());
  }
  std::vector<size_t> index(knobs.size(), 0);
  for(bool more = !knobs.empty(); more;)
  {
    Point p;
    for(size_t i = 0; i < knobs.size(); ++i)
      p.push_back(axes[i][index[i]]);
    if(p != start)
      grid.push_back(p);
    more = false;
    for(size_t i = knobs.size(); i-- > 0;)
    {
      if(++index[i] < axes[i].size())
      {
        more = true;
        break;
      }
      index[i] = 0;
    }
  }
  return grid;
}

std::vector<double> moves(const Knob& k, double value, const std::set<double>& tried)
{
  std::vector<double> result;
  const auto          above = tried.upper_bound(value);
  const auto          below = tried.lower_bound(value);
  const double        down  = below == tried.begin() ? std::max(k.lo, value / 2) : (*std::prev(below) + value) / 2;
  const double        up = above == tried.end() ? std::min(k.hi, value > 0 ? value * 2 : k.step) : (*above + value) / 2;
  for(double candidate : {roundToStep(down, k.step), roundToStep(up, k.step)})
    if(candidate >= k.lo && candidate <= k.hi && !tried.count(candidate))
      result.push_back(candidate);
  return result;
}

std::vector<Point> refinementRound(const std::vector<Knob>& knobs, const Point& centre,
                                   const std::vector<std::set<double>>& triedValues, const std::set<Point>& triedPoints)
{
  std::vector<std::vector<double>> options;
  for(size_t i = 0; i < knobs.size(); ++i)
  {
    options.push_back({centre[i]});
    for(double v : moves(knobs[i], centre[i], triedValues[i]))
      options.back().push_back(v);
  }
  std::vector<std::pair<size_t, Point>> ranked;
  std::vector<size_t>                   index(knobs.size(), 0);
  for(bool more = !knobs.empty(); more;)
  {
    Point  p;
    size_t moved = 0;
    for(size_t i = 0; i < knobs.size(); ++i)
    {
      p.push_back(options[i][index[i]]);
      moved += index[i] != 0;
    }
    if(moved > 0 && !triedPoints.count(p))
      ranked.emplace_back(moved, p);
    more = false;
    for(size_t i = knobs.size(); i-- > 0;)
    {
      if(++index[i] < options[i].size())
      {
        more = true;
        break;
      }
      index[i] = 0;
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Point> round;
  for(auto& r : ranked)
    round.push_back(std::move(r.second));
  return round;
}

SearchResult search(const std::vector<Knob>& knobs, size_t budget,
                    const std::function<Evaluation(const Point&)>& objective, int patience)
{
  int                           idleRounds = 0;
  SearchResult                  result;
  std::vector<std::set<double>> triedValues(knobs.size());
  std::set<Point>               triedPoints;
  auto                          tryPoint = [&](const Point& p, int round) {
    result.trials.push_back({p, objective(p), round});
    triedPoints.insert(p);
    for(size_t i = 0; i < knobs.size(); ++i)
      triedValues[i].insert(p[i]);
    if(beats(result.trials.back().evaluation, result.trials, result.best))
      result.best = result.trials.size() - 1;
  };
  budget = std::max<size_t>(budget, 1);
  for(const Point& p : coarseGrid(knobs))
  {
    if(result.trials.size() == budget)
    {
      result.stopped    = "budget";
      result.coarseBest = result.best;
      return result;
    }
    tryPoint(p, 0);
  }
  result.coarseBest = result.best;
  for(int round = 1;; ++round)
  {
    const size_t             before = result.best;
    const Point              centre = before == kNone ? result.trials[0].point : result.trials[before].point;
    const std::vector<Point> points = refinementRound(knobs, centre, triedValues, triedPoints);
    if(points.empty())
    {
      result.stopped = "converged";
      return result;
    }
    for(const Point& p : points)
    {
      if(result.trials.size() == budget)
      {
        result.stopped = "budget";
        return result;
      }
      tryPoint(p, round);
    }
    idleRounds = result.best == before ? idleRounds + 1 : 0;
    if(idleRounds >= std::max(patience, 1))
    {
      result.stopped = "no improvement";
      return result;
    }
  }
}

}  // namespace clusterlab::tune
