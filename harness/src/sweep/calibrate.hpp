// `clusterlab calibrate`: fits the cost model (trace/cost_model.hpp) to this
// machine's timings, and checks it on scenes it was not fitted on. The
// defaults stay fixed constants; this reports, and is how they were made.
//
// Model, per ray kind (primary, AO), the one cost_ratio uses:
//
//   cost = base + node * (top nodes + nodes) + instance * instances + triangle * triangles   (per ray)
//   predicted ratio = two-level cost / flat cost
//
// fitted to what it predicts, each point's measured ratio r (two-level
// seconds per ray over flat's, the two timed interleaved). In units of the
// base, r * (1 + w . flat) = 1 + w . two-level is linear in the weights w:
//
//   w . (r * flat - two-level) = 1 - r
//
// solved by non-negative least squares (base/least_squares.hpp: no weight
// below zero, ever; an unconstrained fit gives them whenever two counts rise
// together over a knob grid), each row divided by r * (1 + w . flat) from
// the previous solve, so that the residual is the relative error of the
// predicted ratio (three passes; the first with w = 0). The base in
// nanoseconds is then the median over the points of flat seconds per ray /
// (1 + w . flat): what the flat times say the base is; the weights in
// nanoseconds follow. A fit to the seconds per ray themselves, with a base
// per scene (this command's first model), explained 99% of their variance
// and predicted the ratios worse (median errors of 20 to 44% on the shared
// scenes), since what differs between scenes dwarfs what differs between a
// scene's points.
//
// The check: ratio error = median over a scene's points of
// |predicted - measured| / measured, with the fixed weights, the fit on
// all scenes, and the fit on every scene but this one (leave one scene
// out), and the rank correlation of the fixed cost_ratio with the measured
// ratio over the scene's points.
#pragma once

#include "trace/cost_model.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace clusterlab {

// Per-ray counts and time of one timed structure.
struct TimedStructure
{
  double topNodes = 0, instances = 0, nodes = 0, triangles = 0;
  double secondsPerRay = 0;
};

// One point: its flat BVH and its two-level structure, timed interleaved.
struct CalibrationPoint
{
  size_t         scene = 0;  // index of its scene, 0 .. scenes - 1
  TimedStructure flat, twoLevel;
};

struct CostFit
{
  bool        solved = false;  // false: fewer than 4 points
  size_t      points = 0;
  CostWeights weights;  // ns
  CostWeights errors;   // standard errors of the weights, ns (ray: none, 0)
  bool        nodeHeld = false, instanceHeld = false, triangleHeld = false;  // at 0 by the constraint
  double      rSquared = 0;  // the share of the measured ratios' variance the predicted ones explain
};

// The fit above over `points`.
CostFit fitCostModel(const std::vector<CalibrationPoint>& points);

// cost_ratio of a point under `w`, and the point's measured time ratio.
double predictedRatio(const CalibrationPoint& p, const CostWeights& w);
double measuredRatio(const CalibrationPoint& p);

struct SceneCheck
{
  size_t points     = 0;
  double fixedError = 0, fittedError = 0, leftOutError = 0;  // median relative ratio errors; NaN unfitted
  double fixedRho = 0;  // Spearman of the fixed cost_ratio with the measured ratio; NaN under 3 points
};

// Per scene (0 .. scenes - 1): the ratio errors of the fixed weights, of
// the fit on all scenes, and of the fit on all the others; the fixed
// model's rank correlation.
std::vector<SceneCheck> checkScenes(const std::vector<CalibrationPoint>& points, size_t scenes,
                                    const CostWeights& fixed);

// The points of points.jsonl records (a sweep's or a tune's), for the
// primary (ao = false) or the AO rays: records without counts or timing are
// skipped; `scenes` receives the scene names in the order of their indices.
std::vector<CalibrationPoint> calibrationPoints(const std::vector<nlohmann::json>& records, bool ao,
                                                std::vector<std::string>& scenes);

// Reads FOLDER/points.jsonl of every folder, fits both ray kinds and returns
// the report. Throws std::runtime_error for an unreadable folder.
std::string calibrate(const std::vector<std::string>& folders);

}  // namespace clusterlab
