// The search of `clusterlab tune`, apart from any measuring: a coarse grid,
// then rounds of refinement around the best point, until a budget of points
// or a round that improves nothing. Pure and deterministic: the same knobs,
// settings and objective give the same points in the same order.
//
// Refinement works on each knob's values tried so far. Around the best
// point, a knob may move halfway to its nearest tried value below and above
// (beyond the largest tried value: twice the value, up to the knob's upper
// end; below the smallest: half of it, down to the lower end). A round tries
// every combination of those moves (single-knob moves first, then two-knob
// moves, ...), so for two knobs the eight neighbours of a 3x3 stencil whose
// step halves whenever the best point stays put. The search stops after
// `patience` rounds in a row that improve nothing (the default 2: a round at
// the halved step gets its chance), at the budget, or when no move is left:
// values are rounded to the knob's step and a move that rounds onto a value
// already tried is dropped.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace clusterlab::tune {

struct Knob
{
  std::string         name;    // its config key, e.g. "cost_underfill"
  double              start;   // the default config's value: the first point
  std::vector<double> coarse;  // the coarse grid's values (start is added)
  double              lo, hi;  // the range refinement stays in
  double              step;    // resolution: every value is a multiple of it
};

using Point = std::vector<double>;  // one value per knob, in the knobs' order

struct Evaluation
{
  double value    = 0.0;   // lower is better
  bool   feasible = true;  // an infeasible point is never the best
};

struct Trial
{
  Point      point;
  Evaluation evaluation;
  int        round = 0;  // 0: the coarse grid (the default config is its first point)
};

struct SearchResult
{
  std::vector<Trial> trials;                                           // in the order they were tried
  size_t             best       = std::numeric_limits<size_t>::max();  // index into trials; max: none feasible
  size_t             coarseBest = std::numeric_limits<size_t>::max();  // the best of round 0
  std::string        stopped;  // "budget", "no improvement" or "converged" (no untried move left)
};

constexpr size_t kNone = std::numeric_limits<size_t>::max();

inline double roundToStep(double value, double step)
{
  return step > 0 ? std::round(value / step) * step : value;
}

// Objectives within this relative distance are a tie: two settings that
// give the same clusters give the same objective up to the summation order
// of a geometric mean, and a winner by rounding would then be verified in
// time (and reported as a gain) for nothing.
constexpr double kTieTolerance = 1e-9;

// Whether `a` beats the trial at `best` (kNone: anything feasible does).
// Ties keep the earlier point, so the default config wins a tie.
inline bool beats(const Evaluation& a, const std::vector<Trial>& trials, size_t best)
{
  if(!a.feasible)
    return false;
  if(best == kNone)
    return true;
  const double incumbent = trials[best].evaluation.value;
  return a.value < incumbent - kTieTolerance * std::fabs(incumbent);
}

// The coarse grid: the default first, then the cross product of the knobs'
// coarse values in lexicographic order (the default not twice).
inline std::vector<Point> coarseGrid(const std::vector<Knob>& knobs)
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

// The values knob `k` may move to from `value`: halfway to the nearest tried
// value below and above it, or half and twice the value at the ends.
inline std::vector<double> moves(const Knob& k, double value, const std::set<double>& tried)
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

// The points of one round around `centre`: every combination of each knob's
// moves (or staying), fewest knobs moved first, untried points only.
inline std::vector<Point> refinementRound(const std::vector<Knob>& knobs, const Point& centre,
                                          const std::vector<std::set<double>>& triedValues,
                                          const std::set<Point>&               triedPoints)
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

// Runs the search: `objective` is called once per point, the default config
// first, at most `budget` times (at least once).
inline SearchResult search(const std::vector<Knob>& knobs, size_t budget,
                           const std::function<Evaluation(const Point&)>& objective, int patience = 2)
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
