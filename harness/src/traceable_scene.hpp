// Whether Embree can trace a loaded scene, checked before anything is built:
// the bounds of the vertices the triangles use (an unreferenced vertex far
// away must not move the cameras), within the coordinates Embree accepts, of
// non-zero extent and with a triangle that has an area.
#pragma once

#include "run.hpp"
#include "tracing.hpp"

namespace clusterlab {

// Embree refuses ray origins and drops triangle vertices with a coordinate
// beyond about 1.8e18 (its FLT_LARGE): every referenced vertex, glTF camera
// and automatic camera must lie within this of the origin.
inline constexpr float kMaxTraceCoordinate = 1e18f;

// The bounds of the referenced vertices and the cameras a run traces:
// options.cameras (--camera), else every camera of the file unless --views
// was given, else options.views automatic views (views.hpp).
struct TraceableScene
{
  Bounds              bounds;
  std::vector<Camera> views;
  std::string         cameraSource;  // "command line", "gltf" or "automatic"
};
// Throws std::runtime_error with one line that starts with the scene's name
// or path when a vertex or a camera lies beyond kMaxTraceCoordinate, the
// bounds have zero extent, or every triangle has zero area.
TraceableScene traceableScene(const LoadedScene& scene, const RunOptions& options);

}  // namespace clusterlab
