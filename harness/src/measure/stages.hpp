// The stages of a run, each a function that returns plain structs
// (run_record.hpp):
//
//   validateOptions   the one place options are checked (options_check.hpp)
//   prepareScene      the mesh, its clustering items, bounds and views
//   measureFlat       the flat reference: build, warm-up, timed traces, hits
//   measureMethod     one clustering method against that reference
//   assembleRecord    everything run.json and summary.txt report
//   writePictures     the images (report/pictures.hpp)
//   writeReport       run.json and summary.txt (report/run_report.hpp)
//
// runClusterlab (run/run.hpp) runs them in that order. A sweep prepares the
// scene and measures flat once, then calls measureMethod for each method and
// config; a tune does the same for each of its points.
#pragma once

#include "measure/run_options.hpp"
#include "measure/run_record.hpp"

namespace clusterlab {

class EmbreeDevice;  // trace/embree_device.hpp

// The scene of `options`, loaded, checked and with its views.
PreparedScene prepareScene(const RunOptions& options);

// The flat reference (run_record.hpp): built, warmed up, every view traced
// and timed, its AO ray ends found.
FlatReference measureFlat(EmbreeDevice& device, const PreparedScene& scene, const TraceSettings& trace, bool pictures);

// Clusters the scene with `method` and options.cluster, checks, exports
// (options.exportClusters), measures and traces the clustering against the
// flat reference. Throws std::runtime_error, also when a hit disagrees.
// For "file" (method.readsClusters), `file` is the clustering to read: the
// result is named after it and its config is the file's content hash.
MethodResult measureMethod(EmbreeDevice& device, const PreparedScene& scene, const FlatReference& flat,
                           const ClusteringMethod& method, const RunOptions& options,
                           const NamedClusters* file = nullptr);

// Everything the report writes, from the stages' results.
RunRecord assembleRecord(const RunOptions& options, const PreparedScene& scene, const FlatReference& flat,
                         std::vector<MethodResult> methods);

}  // namespace clusterlab
