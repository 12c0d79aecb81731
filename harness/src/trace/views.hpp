// The cameras a run traces: the command line's (--camera), the glTF file's,
// or automatic views framed on the scene's vertices.
#pragma once

#include "trace/rays.hpp"

#include <optional>
#include <string>
#include <vector>

namespace clusterlab {

// The automatic views, deterministic: oblique, front, top (the first `count`,
// at most 3). Each looks from its direction at the middle of the points as
// they project onto the image, from the smallest distance at which every
// point is inside the view at the image's aspect ratio (with a 5% margin), so
// that a long thin scene (a race track, a terrain strip) fills the image
// rather than its bounding box.
//
// `up` is the scene's up axis (--up; glTF's convention is y): "top" looks
// down it and every view's up vector is the component of it orthogonal to
// the view direction, so a recorded camera pastes into another renderer.
enum class UpAxis
{
  x,
  y,
  z
};
std::optional<UpAxis> parseUpAxis(const std::string& text);  // "x", "y" or "z"
const char*           upAxisName(UpAxis axis);
std::vector<Camera>   automaticViews(const std::vector<Vec3>& points, uint32_t count, float aspect = 4.0f / 3.0f,
                                     UpAxis up = UpAxis::y);
// Framed on the box's eight corners.
std::vector<Camera> automaticViews(const Bounds& bounds, uint32_t count, float aspect = 4.0f / 3.0f);

// The fraction of the image a mesh covers from `camera`, at the centres of
// a kCoverageWidth x kCoverageHeight grid of pixels (a triangle between the
// centres adds its area to its cell's share): an estimate of the share of
// primary rays that hit, made without tracing.
inline constexpr uint32_t kCoverageWidth = 128, kCoverageHeight = 96;
float                     imageCoverage(const TriangleMesh& mesh, const Camera& camera, float aspect);

// A view that covers less than this is turned until it sees the scene.
inline constexpr float kMinCoverage = 0.10f;

// automaticViews of the mesh's referenced vertices, each checked: a view
// that would cover less than kMinCoverage (a terrain seen edge-on from the
// front, a thin wall from the top) is turned to 30, 45 or 60 degrees of
// elevation above the horizon (a top view: down to them), the first that
// covers 1.5 kMinCoverage, else the one of them that covers most if that is
// kMinCoverage; when none is (a sparse scene) the view is kept.
// `notes` gets a line per view turned or kept below kMinCoverage.
std::vector<Camera> meshViews(const TriangleMesh& mesh, uint32_t count, float aspect, UpAxis up,
                              std::vector<std::string>& notes);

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
