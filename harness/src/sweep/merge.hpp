// `clusterlab merge DIR... --out DIR`: joins the shard folders of one sweep
// into one folder that is the unsharded sweep's (points.jsonl in grid
// order, points.csv, sweep.json with the correlation summary), so that
// compare, the plots and `sweep --resume` (for the sheets) take it.
#pragma once

#include "sweep/sweep_grid.hpp"

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace clusterlab {

// Refuses, with a one-line reason and before writing anything, folders of
// different grids or shard counts, a shard given twice, a missing shard, an
// incomplete shard and a damaged record. The output folder must be absent or
// empty; it is written beside its place and renamed in. Returns it; the
// summary (shards, points, correlations) goes to `text`. A grid of more than
// `maxPoints` is refused before it is expanded.
std::string mergeSweeps(const std::vector<std::string>& shards, const std::string& out, const std::string& commandLine,
                        std::ostream& text, uint64_t maxPoints = kDefaultMaxGridPoints);

}  // namespace clusterlab
