// `clusterlab sweep`: every point of a grid of knob settings measured
// against one flat reference per scene. Per scene: prepareScene and
// measureFlat once, then measureMethod per point, each record appended to
// points.jsonl as soon as it is measured; at the end points.csv, sweep.json
// (grid, environment, command line, the correlation summary, timings) and,
// for an unsharded sweep with images, the comparison sheets.
#pragma once

#include "base/metric_catalogue.hpp"
#include "measure/run_options.hpp"
#include "measure/run_record.hpp"
#include "sweep/sweep_grid.hpp"

#include <string>

namespace clusterlab {

struct SweepOptions
{
  RunOptions  base;  // the run's options; the knobs come from lists
  KnobLists   lists;
  Shard       shard;
  bool        resume    = false;
  std::string metric    = kDefaultRankingMetric;  // ranks points for the sheets, named in sweep.json
  uint64_t    maxPoints = kDefaultMaxGridPoints;  // --max-points: larger grids are refused before any work
};

// Runs the sweep (or this shard of it) into options.base.out and returns
// the folder. Throws std::runtime_error with a one-line reason before any
// work for a bad grid or folder; Interrupted after SIGINT or SIGTERM, with
// every completed point kept.
std::string runSweep(const SweepOptions& options, std::ostream& out, std::ostream& err);

}  // namespace clusterlab
