// The pictures of a sweep or tune folder (heatmaps, line plots, Pareto
// plots; scripts/plot_sweep.py draws them with matplotlib from points.jsonl).
#pragma once

#include <string>

namespace clusterlab {

// Runs scripts/plot_sweep.py on `folder` for `metric` when Debian's
// /usr/bin/python3 with matplotlib is there; otherwise, or when the script
// is not found, prints one line on stderr saying why the pictures were
// skipped. Returns whether the pictures were drawn. Never throws.
bool drawSweepPlots(const std::string& folder, const std::string& metric);

// Where plot_sweep.py is: next to the executable (an installed copy), else
// the source tree's scripts/ (CLUSTERLAB_SOURCE_DIR); empty when neither.
std::string plotScriptPath();

}  // namespace clusterlab
