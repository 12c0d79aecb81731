// The pictures of a sweep or tune folder (heatmaps, line plots, Pareto
// plots; scripts/plot_sweep.py draws them with matplotlib from points.jsonl).
#pragma once

#include <string>

namespace clusterlab {

// Runs scripts/plot_sweep.py on `folder` for `metric` when Debian's
// /usr/bin/python3 with matplotlib is there. Returns "" when the pictures
// were drawn, else one line saying why they were skipped (the script or
// matplotlib missing, the script refused its input), for the caller to print
// as a warning. Throws std::runtime_error when the script could not write a
// picture (exit 4: a full disk), since the folder would then look complete
// without being so.
std::string drawSweepPlots(const std::string& folder, const std::string& metric);

// Where plot_sweep.py is: next to the executable (an installed copy), else
// the source tree's scripts/ (CLUSTERLAB_SOURCE_DIR); empty when neither.
std::string plotScriptPath();

}  // namespace clusterlab
