// The run's images of view 0: flat's ambient occlusion and trace time, and
// for each clustering its clusters, cluster visits and trace time (PNG, and
// EXR of the raw values), then one comparison sheet. Heatmaps of one kind
// share a scale across methods.
#pragma once

#include "measure/run_record.hpp"

#include <string>
#include <vector>

namespace clusterlab {

// The top of a shared heatmap scale: the 99th percentile of every map's
// values (at least 1), so that a few outliers do not flatten the maps.
float percentile99(std::vector<float> values);

// Writes the images into `folder` and returns their names. Methods without
// pictures (flat) get none. Throws std::runtime_error when a file cannot be
// written.
PictureFiles writePictures(const std::string& folder, const FlatReference& flat,
                           const std::vector<MethodResult>& methods, const TraceSettings& trace);

}  // namespace clusterlab
