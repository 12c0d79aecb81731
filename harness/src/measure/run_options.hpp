// What a run is asked to do: the options of `clusterlab run` (sweep and tune
// fill the same struct for each of their points), the ranges they must lie
// in and the constants of the memory estimate.
#pragma once

#include "base/build_features.hpp"
#include "cluster/methods.hpp"
#include "scene/mesh.hpp"
#include "trace/rays.hpp"
#include "trace/traceable_scene.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

// --clusters NAME=FILE: a clustering of one's own (a .clu file), measured
// as the method NAME beside the --method methods.
struct NamedClusters
{
  std::string name, path;
};

struct RunOptions
{
  std::string                scene     = "terrain";  // a built-in name or a .gltf/.glb path
  uint32_t                   triangles = 1'000'000;  // budget of a built-in scene
  std::vector<std::string>   methods{"clusterlib", "morton", "index"};
  ClusterSettings            cluster;
  std::vector<NamedClusters> clusterFiles;    // measured after `methods`, in order
  std::string                exportClusters;  // folder for METHOD.clu
  // trace.threads is the run's thread limit: clustering, builds and tracing.
  TraceSettings    trace;
  std::vector<int> pinCpus;  // --pin: the CPUs the run's threads stay on; empty: wherever the OS puts them
  // Timed repeats of every method against flat (measure/timing_protocol.hpp).
  // A run times 3 by default (a median and a range); a sweep and a tune 1,
  // since their many points make the trend, and tune verifies its winner
  // with repeats of its own.
  uint32_t repeats = 3;
  // --repeat-until: after `repeats`, repeat on until the default estimator's
  // interval (base/timing_estimators.hpp) is within this share of the ratio
  // on each side, for primary and AO rays (0: off, `repeats` exactly), but
  // at most `maxRepeats` repeats and `repeatSeconds` seconds per method.
  double              repeatUntil   = 0.0;
  uint32_t            maxRepeats    = 30;
  double              repeatSeconds = 60.0;
  uint32_t            views         = 3;      // automatic views: used when there is no --camera nor a glTF camera
  bool                viewsGiven    = false;  // --views given: automatic views even when the file has cameras
  std::vector<Camera> cameras;                // --camera: these views, nothing else
  UpAxis              up = UpAxis::y;         // --up: the scene's up axis for the automatic views
  std::string         embreeConfig;           // appended to Embree's device configuration
  std::string         out;                    // results folder; default results/runs/SCENE-TIME
  // A run's images; off by default in a build without OpenImageIO, whose
  // command line asks for them unless --no-images (validateOptions refuses).
  bool images               = kImagesBuilt;
  bool ignoreMemoryEstimate = false;  // run even when the estimate exceeds the memory
  // Whether --method and --triangles were given (the command line sets
  // them): --method with --clusters is refused, --triangles with a glTF
  // scene is warned about.
  bool        methodsGiven = false, trianglesGiven = false;
  std::string commandLine;

  // The views these options ask for (traceable_scene.hpp).
  ViewRequest viewRequest() const
  {
    return {cameras, views, viewsGiven, float(trace.width) / float(trace.height > 0 ? trace.height : 1u), up};
  }
};

// The accepted ranges of the numeric options: validateOptions checks them and
// the command's help shows them. Far beyond any useful value, small enough
// that no product of them overflows.
namespace limits {
constexpr uint32_t kMinTriangles = 2, kMaxTriangles = uint32_t(kMaxSceneTriangles);  // a built-in scene's budget
constexpr float    kMaxCostWeight    = 1000.0f;  // underfill, overlap, underfill-vertices
constexpr uint32_t kMaxImageSide     = 16384;
constexpr uint32_t kMaxViews         = 3;   // the automatic views there are
constexpr size_t   kMaxCameras       = 64;  // --camera
constexpr uint32_t kMaxAoSamples     = 1024;
constexpr float    kMaxAoDistance    = 10.0f;  // scene diagonals
constexpr int      kMaxThreads       = 1024;
constexpr uint32_t kMaxRepeats       = 1000;
constexpr double   kMaxRepeatSeconds = 86400.0;
constexpr size_t   kMaxEmbreeConfig  = 256;  // characters of --embree-config
}  // namespace limits

// What a run needs, roughly, measured as peak resident memory of
// `clusterlab run` (clusterlib with a vertex limit, meshopt and morton: about
// 470 bytes per triangle; about 660 bytes per pixel at 8 AO samples, 9 more
// per AO sample, with images), rounded up. Refusing from an estimate avoids a
// bad_alloc or the OOM killer after minutes of work. Per pixel and view, the
// flat reference also keeps each hit's exact frame (trace/tracing.hpp's
// HitFrame, 28 bytes) for every method's exact counts; with images, every
// method keeps 7 floats a pixel and view until all ran (ViewPictures).
namespace memory {
constexpr uint64_t kBytesPerTriangle = 500, kBytesPerPixel = 700, kBytesPerAoSample = 16;
constexpr uint64_t kBytesPerPixelView = 28, kBytesPerPictureCell = 28;
}  // namespace memory

}  // namespace clusterlab
