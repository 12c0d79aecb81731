// `clusterlab run --replay RUN.json`: the options of the run a run.json
// records (scene, triangle budget, methods and their knobs, cameras, rays,
// Embree configuration, threads, images), so that running them again gives
// the same deterministic figures. Reads run.json; run_report.cpp writes it.
#pragma once

#include "measure/run_options.hpp"

#include <string>

namespace clusterlab {

// Throws std::runtime_error with a one-line reason naming the file when it
// cannot be read, is not a clusterlab run.json, or lacks what a replay
// needs (records written before cameras and the triangle budget were).
RunOptions replayOptions(const std::string& runJsonPath);

}  // namespace clusterlab
