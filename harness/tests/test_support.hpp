// What the harness's tests share: a scratch folder, the shared scenes, a
// small trace and a mesh whose answers can be worked out by hand.
#pragma once

#include "base/thread_limit.hpp"
#include "measure/options_check.hpp"
#include "measure/stages.hpp"
#include "run/run.hpp"
#include "scene/mesh.hpp"
#include "scene/shared_scenes.hpp"
#include "test_scratch.hpp"
#include "trace/embree_device.hpp"
#include "trace/rays.hpp"

#include <iostream>
#include <stdexcept>
#include <string>

namespace clusterlab::test {

// A run as the command makes it: the summary on stdout, warnings on stderr.
inline std::string runClusterlab(const RunOptions& o)
{
  return clusterlab::runClusterlab(o, std::cout, std::cerr);
}

// The one-line error runClusterlab gives for these options, or "" if none.
inline std::string runError(const RunOptions& o)
{
  try
  {
    runClusterlab(o);
  }
  catch(const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}

// The options of a run of a few hundred milliseconds: a built-in scene of
// `triangles`, 2 views of width x 3/4 width, no images.
inline RunOptions smallRun(const std::string& scene, uint32_t triangles, uint32_t width, uint32_t aoSamples)
{
  RunOptions o;
  o.scene           = scene;
  o.triangles       = triangles;
  o.trace.width     = width;
  o.trace.height    = width * 3 / 4;
  o.trace.aoSamples = aoSamples;
  o.views           = 2;
  o.images          = false;
  return o;
}

// A scene prepared and its flat reference measured as a run does, under
// the options' thread limit, for tests of measureMethod.
struct MeasuredScene
{
  explicit MeasuredScene(const RunOptions& o)
      : limit(o.trace.threads), scene(prepareScene(o)), device(o.trace.threads),
        flat(measureFlat(device, scene, o.trace, false))
  {
  }
  MethodResult measure(const RunOptions& o, const std::string& method = "clusterlib")
  {
    return measureMethod(device, scene, flat, *findMethod(method), o);
  }

  ThreadLimit   limit;
  PreparedScene scene;
  EmbreeDevice  device;
  FlatReference flat;
};

inline TraceSettings smallTrace(uint32_t size = 96)
{
  TraceSettings s;
  s.width = size, s.height = size * 3 / 4, s.aoSamples = 4;
  return s;
}

// Two quads (4 triangles) facing +z at z = 0, both y in [0, 1]: quad A at x
// in [x0, x0 + 1] (triangles 0 and 1), quad B at x in [x1, x1 + 1]
// (triangles 2 and 3). Each quad is corners (x, 0), (x + 1, 0), (x + 1, 1),
// (x, 1) as vertices b..b+3, triangles (b, b+1, b+2) and (b, b+2, b+3).
inline TriangleMesh twoQuads(float x0 = 0.0f, float x1 = 100.0f)
{
  TriangleMesh m;
  for(float x : {x0, x1})
  {
    const uint32_t b = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {{x, 0, 0}, {x + 1, 0, 0}, {x + 1, 1, 0}, {x, 1, 0}});
    m.triangles.push_back({b, b + 1, b + 2});
    m.triangles.push_back({b, b + 2, b + 3});
  }
  return m;
}

}  // namespace clusterlab::test
