// `clusterlab run`: every stage of measure/stages.hpp in order, into one
// results folder.
#pragma once

#include "measure/run_options.hpp"

#include <ostream>
#include <string>

namespace clusterlab {

// Runs every stage and writes the results folder; returns its path. The
// summary table goes to `out`, warnings to `err` as they arise. Throws
// std::runtime_error with a one-line reason.
std::string runClusterlab(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace clusterlab
