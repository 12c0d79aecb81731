// The cameras a run traces: the command line's (--camera), the glTF file's,
// or automatic views framed on the scene's vertices.
#pragma once

#include "trace/tracing.hpp"

#include <string>
#include <vector>

namespace clusterlab {

// The automatic views, deterministic: oblique, front, top (the first `count`,
// at most 3). Each looks from its direction at the middle of the points as
// they project onto the image, from the smallest distance at which every
// point is inside the view at the image's aspect ratio (with a 5% margin), so
// that a long thin scene (a race track, a terrain strip) fills the image
// rather than its bounding box.
std::vector<Camera> automaticViews(const std::vector<Vec3>& points, uint32_t count, float aspect = 4.0f / 3.0f);
// Framed on the box's eight corners.
std::vector<Camera> automaticViews(const Bounds& bounds, uint32_t count, float aspect = 4.0f / 3.0f);

// The positions the triangles use, each once, in first-use order: an
// unreferenced vertex must not move the cameras.
std::vector<Vec3> referencedPositions(const TriangleMesh& mesh);

// "ex,ey,ez,tx,ty,tz,ux,uy,uz,fovy_deg", as --camera takes it and run.json's
// cameras give it: eye, target, up and the vertical field of view in
// degrees. Written with enough digits that reading it back gives the same
// floats, and so the same rays. parseCamera throws std::runtime_error with a
// one-line reason.
Camera      parseCamera(const std::string& text);
std::string cameraText(const Camera& camera);
double      degrees(float radians);
float       radiansFromDegrees(double degrees);

}  // namespace clusterlab
