// The run's images. Of view 1: flat's ambient occlusion and trace time, and
// for each clustering its clusters, cluster visits, boxes pierced and trace
// time (PNG, and EXR of the raw values). Of every view: a comparison sheet,
// one row per method, with clusters, visits and pierced boxes of primary and
// of AO rays (per pixel the mean over its AO rays) and trace time. In a
// view, heatmaps of one kind share a scale across methods.
#pragma once

#include "measure/run_record.hpp"

#include <string>
#include <vector>

namespace clusterlab {

// The top of a shared heatmap scale: the 99th percentile of every map's
// values (at least 1), so that a few outliers do not flatten the maps.
float percentile99(std::vector<float> values);

// One map of a kind (visits, time) and the method it belongs to.
struct NamedMap
{
  std::string               name;
  const std::vector<float>* values = nullptr;
};
// The shared scale of maps of one kind: percentile99 of the maps pooled,
// leaving out a map whose own 99th percentile is more than
// kOffScaleFactor times the lowest map's (index's hundreds of boxes per ray
// would paint every other method in its darkest colour). The left-out maps
// clip, and the clip note names them.
inline constexpr float kOffScaleFactor = 10.0f;
struct SharedScale
{
  float                    max = 1.0f;
  std::vector<std::string> offScale;  // the names left out
  std::string              note;      // for HeatScale::clipNote
};
SharedScale sharedScale(const std::vector<NamedMap>& maps);

// Writes the images into `folder` and returns their names. Methods without
// pictures (flat) get none. Throws std::runtime_error when a file cannot be
// written.
PictureFiles writePictures(const std::string& folder, const FlatReference& flat,
                           const std::vector<MethodResult>& methods, const TraceSettings& trace);

}  // namespace clusterlab
