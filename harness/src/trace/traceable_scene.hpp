// Whether Embree can trace a loaded scene, checked before anything is built:
// the bounds of the vertices the triangles use (an unreferenced vertex far
// away must not move the cameras), within the coordinates Embree accepts, of
// non-zero extent and with a triangle that has an area.
#pragma once

#include "scene/scene_lookup.hpp"
#include "trace/rays.hpp"
#include "trace/views.hpp"

#include <string>
#include <vector>

namespace clusterlab {

// Embree refuses ray origins and drops triangle vertices with a coordinate
// beyond about 1.8e18 (its FLT_LARGE): every referenced vertex, glTF camera
// and automatic camera must lie within this of the origin.
inline constexpr float kMaxTraceCoordinate = 1e18f;

// Which views a run asks for: `cameras` (--camera), else every camera of the
// file unless automatic views were asked for by number (--views), else
// `automaticViews` automatic views (views.hpp) of the image's aspect.
struct ViewRequest
{
  std::vector<Camera> cameras;
  uint32_t            automaticViews = 3;
  bool                automaticGiven = false;  // --views given: automatic views even when the file has cameras
  float               aspect         = 4.0f / 3.0f;
  UpAxis              up             = UpAxis::y;  // --up: the scene's up axis for the automatic views
};

// The bounds of the referenced vertices and the cameras a run traces.
struct TraceableScene
{
  Bounds                   bounds;
  std::vector<Camera>      views;
  std::string              cameraSource;  // "command line", "gltf" or "automatic"
  std::vector<std::string> notes;         // one line per automatic view turned to see the scene (meshViews)
};
// Throws std::runtime_error with one line that starts with the scene's name
// or path when a vertex or a camera lies beyond kMaxTraceCoordinate, the
// bounds have zero extent, or every triangle has zero area.
TraceableScene traceableScene(const LoadedScene& scene, const ViewRequest& request);

}  // namespace clusterlab
