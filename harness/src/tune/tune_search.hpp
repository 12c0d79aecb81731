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

// `value` rounded to a multiple of `step` (0: as it is).
double roundToStep(double value, double step);

// Objectives within this relative distance are a tie: two settings that
// give the same clusters give the same objective up to the summation order
// of a geometric mean, and a winner by rounding would then be verified in
// time (and reported as a gain) for nothing.
constexpr double kTieTolerance = 1e-9;

// Whether `a` beats the trial at `best` (kNone: anything feasible does).
// Ties keep the earlier point, so the default config wins a tie.
bool beats(const Evaluation& a, const std::vector<Trial>& trials, size_t best);

// The coarse grid: the default first, then the cross product of the knobs'
// coarse values in lexicographic order (the default not twice).
std::vector<Point> coarseGrid(const std::vector<Knob>& knobs);

// The values knob `k` may move to from `value`: halfway to the nearest tried
// value below and above it, or half and twice the value at the ends.
std::vector<double> moves(const Knob& k, double value, const std::set<double>& tried);

// The points of one round around `centre`: every combination of each knob's
// moves (or staying), fewest knobs moved first, untried points only.
std::vector<Point> refinementRound(const std::vector<Knob>& knobs, const Point& centre,
                                   const std::vector<std::set<double>>& triedValues,
                                   const std::set<Point>&               triedPoints);

// Runs the search: `objective` is called once per point, the default config
// first, at most `budget` times (at least once).
SearchResult search(const std::vector<Knob>& knobs, size_t budget,
                    const std::function<Evaluation(const Point&)>& objective, int patience = 2);

}  // namespace clusterlab::tune
