// What `clusterlab tune` prints and writes: the summary (the best settings,
// the gains against the default config and the baselines, a ready-to-paste
// `clusterlab run` and `nvcluster_Config`) and tune.json.
#pragma once

#include "tune/tune_outcome.hpp"

#include <string>

namespace clusterlab::tune {

// A ready-to-paste `clusterlab run` for `scene` at `settings`, with the
// trace options of `options` that differ from run's defaults.
std::string runCommandFor(const std::string& scene, const ClusterSettings& settings, const TuneOptions& options);
// `nvcluster_Config config{...};` at `settings`: designated initialisers in
// the struct's order (C++20), fields at nvcluster's defaults left out, and a
// comment for C users, whose omitted fields would be zero instead.
std::string nvclusterInitializer(const ClusterSettings& settings);

// The summary as printed and written to summary.txt.
std::string tuneSummary(const TuneOptions& options, const TuneOutcome& outcome);
// tune.json's text: "tool", "kind": "tune", "metric" (the objective, which
// the pictures take), the knobs, every point with its per-scene figures,
// the default, the best, the coarse grid's best and the baselines.
std::string tuneJson(const TuneOptions& options, const TuneOutcome& outcome);

// Writes tune.json and summary.txt into `folder`; returns the summary for
// the caller to show. Throws std::runtime_error when a file cannot be
// written.
std::string writeTuneReport(const std::string& folder, const TuneOptions& options, const TuneOutcome& outcome);

}  // namespace clusterlab::tune
