// `clusterlab calibrate`: fits the cost model's weights (trace/cost_model.hpp)
// to this machine's timings, so that a user can check how well the model
// explains the time on their CPU. The defaults stay fixed constants; this
// only reports.
//
// Model, per ray kind (primary, AO), over every point and both structures:
//
//   seconds per ray = base[scene] + node * (top nodes + nodes) + instance * instances + triangle * triangles
//
// where `base[scene]` is the per-ray work outside traversal (ray generation,
// the AO directions, the hit record), one unknown per scene because it
// differs between scenes (how many rays hit, how far they go) but not between
// a scene's points; a flat point gives one sample (its flat counts and
// 1 / flat Mrays/s) and a clustered one another (its two-level counts and
// 1 / two-level Mrays/s). Ordinary least squares; R^2 is the share of the
// samples' variance the fit explains. A single shared base was the first
// model: pooled over scenes it has to absorb their differences, and on
// three shared scenes it explained less (R^2 0.75 against 0.88, doc/tune.md).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace clusterlab {

// One timed structure: its per-ray counts and its measured seconds per ray.
struct CalibrationSample
{
  size_t scene    = 0;  // index of its base, 0 .. scenes - 1
  double topNodes = 0, instances = 0, nodes = 0, triangles = 0;
  double secondsPerRay = 0;
};

struct CalibrationFit
{
  size_t              samples = 0;
  bool                solved  = false;  // false: too few samples or the counts do not vary independently
  std::vector<double> base;             // seconds, per scene
  double              node = 0, instance = 0, triangle = 0;  // seconds
  // Their standard errors (seconds), from the residuals: a weight whose
  // error is near its size is not told apart from the others by these
  // points (node and triangle counts often rise together).
  double nodeError = 0, instanceError = 0, triangleError = 0;
  double rSquared = 0;
};

// Least squares of the model above; unsolved with fewer samples than
// unknowns + 1 (scenes + 3) or when the normal equations are singular.
CalibrationFit fitCostWeights(const std::vector<CalibrationSample>& samples);

// The samples of points.jsonl records (a sweep's or a tune's), for the
// primary (ao = false) or the AO rays: records without counts or timing are
// skipped. The flat sample of one flat reference is taken once per scene;
// `scenes` receives the scene names in the order of their indices.
std::vector<CalibrationSample> calibrationSamples(const std::vector<nlohmann::json>& records, bool ao,
                                                  std::vector<std::string>& scenes);

// Reads FOLDER/points.jsonl of every folder, fits both ray kinds and returns
// the report. Throws std::runtime_error for an unreadable folder.
std::string calibrate(const std::vector<std::string>& folders);

}  // namespace clusterlab
