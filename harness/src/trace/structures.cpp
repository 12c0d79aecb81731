#include "trace/structures.hpp"

#include "trace/embree_ray.hpp"

#include "base/parallel_for.hpp"
#include "base/timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace clusterlab {
namespace {

// A triangle geometry of `count` triangles: triangle k is mesh triangle
// triangleOf(k). Vertices are copied per triangle (3 per triangle), so a
// cluster's geometry holds only its own triangles.
template <class TriangleOf>
RTCGeometry makeTriangles(RTCDevice device, const TriangleMesh& mesh, uint32_t count, TriangleOf triangleOf)
{
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), size_t(count) * 3));
  auto* indices  = static_cast<uint32_t*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), count));
  if(vertices == nullptr || indices == nullptr)
  {
    rtcReleaseGeometry(geometry);
    throw std::runtime_error("Embree could not allocate a geometry buffer");
  }
  for(uint32_t k = 0; k < count; ++k)
  {
    const Tri& t = mesh.triangles[triangleOf(k)];
    for(uint32_t j = 0; j < 3; ++j)
    {
      const Vec3& p = mesh.positions[t[j]];
      for(uint32_t a = 0; a < 3; ++a)
        vertices[(size_t(k) * 3 + j) * 3 + a] = p[a];
      indices[size_t(k) * 3 + j] = k * 3 + j;
    }
  }
  rtcCommitGeometry(geometry);
  return geometry;
}

void checkError(EmbreeDevice& device, const char* what)
{
  const std::string error = device.takeError();
  if(!error.empty())
    throw std::runtime_error(std::string(what) + ": " + error);
}

// Runs build() and returns its wall time and the Embree memory it added;
// throws with `what` when Embree reported an error meanwhile.
template <class Build> BuildStats timedBuild(EmbreeDevice& device, const char* what, const Build& build)
{
  const int64_t bytesBefore = device.bytesInUse();
  const auto    start       = std::chrono::steady_clock::now();
  build();
  BuildStats stats;
  stats.seconds = secondsSince(start);
  stats.bytes   = device.bytesInUse() - bytesBefore;
  checkError(device, what);
  return stats;
}

// A scene of high build quality, the one the harness gives every structure.
EmbreeScene newScene(EmbreeDevice& device)
{
  EmbreeScene scene(rtcNewScene(device.handle()));
  rtcSetSceneBuildQuality(scene.handle(), RTC_BUILD_QUALITY_HIGH);
  return scene;
}

// Sets the data a user geometry's callbacks read. Embree calls the bounds
// callback from its own build threads, whose start TSan cannot see inside
// libembree3.so: what was written to `data` so far happens before those
// calls, and each bounds callback acquires there first (tsan_sync.hpp; both
// are empty outside a TSan build).
void setCallbackData(RTCGeometry geometry, void* data)
{
  rtcSetGeometryUserData(geometry, data);
  tsan::release(data);
}

// Counting structure callbacks (N = 1: single rays only).
void clusterBounds(const RTCBoundsFunctionArguments* args)
{
  tsan::acquire(args->geometryUserPtr);
  *args->bounds_o = static_cast<const ClusteredStructures::ClusterUserData*>(args->geometryUserPtr)->bounds;
}

void clusterIntersect(const RTCIntersectFunctionNArguments* args)
{
  if(args->N != 1 || args->valid[0] != -1)
    return;
  auto*       data   = static_cast<const ClusteredStructures::ClusterUserData*>(args->geometryUserPtr);
  auto*       ctx    = reinterpret_cast<CountingContext*>(args->context);
  auto*       rayhit = reinterpret_cast<RTCRayHit*>(args->rayhit);
  const float before = rayhit->ray.tfar;
  ++ctx->visits;
  tallyOne(ctx->clusterVisits, args->geomID);  // geometry c is cluster c
  RTCRayHit inner  = *rayhit;
  inner.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext plain;
  rtcInitIntersectContext(&plain);
  rtcIntersect1(data->bottom, &plain, &inner);
  if(inner.hit.geomID != RTC_INVALID_GEOMETRY_ID && inner.ray.tfar < before)
  {
    rayhit->ray.tfar   = inner.ray.tfar;
    rayhit->hit        = inner.hit;
    rayhit->hit.geomID = args->geomID;  // the cluster; primID is the triangle within it
  }
}

void clusterOccluded(const RTCOccludedFunctionNArguments* args)
{
  if(args->N != 1 || args->valid[0] != -1)
    return;
  auto* data = static_cast<const ClusteredStructures::ClusterUserData*>(args->geometryUserPtr);
  auto* ctx  = reinterpret_cast<CountingContext*>(args->context);
  auto* ray  = reinterpret_cast<RTCRay*>(args->ray);
  ++ctx->visits;
  tallyOne(ctx->clusterVisits, args->geomID);
  RTCIntersectContext plain;
  rtcInitIntersectContext(&plain);
  rtcOccluded1(data->bottom, &plain, ray);
}

// Pierce structure callbacks: the segment rides in the context, and a
// candidate's own box decides.
struct PierceContext
{
  RTCIntersectContext                context;  // first: Embree passes this pointer back
  const Segment*                     segment = nullptr;
  const std::vector<nvcluster_AABB>* boxes   = nullptr;
  uint32_t                           count   = 0;
  uint64_t*                          perBox  = nullptr;
};

void pierceBounds(const RTCBoundsFunctionArguments* args)
{
  tsan::acquire(args->geometryUserPtr);
  const auto&           boxes = *static_cast<const std::vector<nvcluster_AABB>*>(args->geometryUserPtr);
  const nvcluster_AABB& b     = boxes[args->primID];
  // Padded by a little more than float rounding, so that Embree's own box
  // test never drops a box that pierces() counts (a grazing or planar one).
  float size = 0.0f;
  for(int a = 0; a < 3; ++a)
    size = std::max({size, std::fabs(b.bboxMin[a]), std::fabs(b.bboxMax[a]), b.bboxMax[a] - b.bboxMin[a]});
  const float pad = size * 1e-5f + 1e-30f;
  *args->bounds_o = RTCBounds{b.bboxMin[0] - pad, b.bboxMin[1] - pad, b.bboxMin[2] - pad, 0.0f,
                              b.bboxMax[0] + pad, b.bboxMax[1] + pad, b.bboxMax[2] + pad, 0.0f};
}

void pierceIntersect(const RTCIntersectFunctionNArguments* args)
{
  if(args->N != 1 || args->valid[0] != -1)
    return;
  auto* ctx = reinterpret_cast<PierceContext*>(args->context);
  if(pierces(*ctx->segment, (*ctx->boxes)[args->primID]))
  {
    ++ctx->count;
    tallyOne(ctx->perBox, args->primID);
  }
}

}  // namespace

FlatStructure::FlatStructure(EmbreeDevice& device, const TriangleMesh& mesh) : m_mesh(&mesh)
{
  m_stats = timedBuild(device, "building the flat structure", [&] {
    m_scene = newScene(device);
    RTCGeometry geometry =
        makeTriangles(device.handle(), mesh, uint32_t(mesh.triangles.size()), [](uint32_t k) { return k; });
    rtcAttachGeometry(m_scene.handle(), geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(m_scene.handle());
  });
}

ClusteredStructures::ClusteredStructures(EmbreeDevice& device, const TriangleMesh& mesh,
                                         std::shared_ptr<const Clustering> clustering, bool parallel)
    : m_mesh(&mesh), m_clustering(std::move(clustering))
{
  const Clustering& source       = *m_clustering;
  const size_t      clusterCount = source.ranges.size();
  m_bottomScenes.resize(clusterCount);
  m_userData.resize(clusterCount);

  // Bottom level: one scene per cluster, committed in parallel.
  m_bottom = timedBuild(device, "building the bottom-level scenes", [&] {
    auto buildOne = [&](size_t c) {
      const nvcluster_Range r = source.ranges[c];
      m_bottomScenes[c]       = newScene(device);
      RTCScene    scene       = m_bottomScenes[c].handle();
      RTCGeometry geometry =
          makeTriangles(device.handle(), mesh, r.count, [&](uint32_t k) { return source.items[r.offset + k]; });
      rtcAttachGeometry(scene, geometry);
      rtcReleaseGeometry(geometry);
      rtcCommitScene(scene);
      RTCBounds bounds;
      rtcGetSceneBounds(scene, &bounds);
      m_userData[c] = ClusterUserData{scene, bounds};
    };
    if(parallel)
      parallelFor(clusterCount, buildOne);
    else
      for(size_t c = 0; c < clusterCount; ++c)
        buildOne(c);
  });

  // Top level of instances; instance c is cluster c (attach order = geomID).
  m_top = timedBuild(device, "building the top-level scene", [&] {
    const float identity[12]{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    m_twoLevel = newScene(device);
    for(size_t c = 0; c < clusterCount; ++c)
    {
      RTCGeometry instance = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_INSTANCE);
      rtcSetGeometryInstancedScene(instance, m_bottomScenes[c].handle());
      rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
      rtcCommitGeometry(instance);
      rtcAttachGeometryByID(m_twoLevel.handle(), instance, unsigned(c));
      rtcReleaseGeometry(instance);
    }
    rtcCommitScene(m_twoLevel.handle());
  });

  // Counting top level: user geometries over the same bottom scenes.
  m_countingTop = timedBuild(device, "building the counting structure", [&] {
    m_counting = newScene(device);
    for(size_t c = 0; c < clusterCount; ++c)
    {
      RTCGeometry user = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(user, 1);
      setCallbackData(user, &m_userData[c]);
      rtcSetGeometryBoundsFunction(user, &clusterBounds, nullptr);
      rtcSetGeometryIntersectFunction(user, &clusterIntersect);
      rtcSetGeometryOccludedFunction(user, &clusterOccluded);
      rtcCommitGeometry(user);
      rtcAttachGeometryByID(m_counting.handle(), user, unsigned(c));
      rtcReleaseGeometry(user);
    }
    rtcCommitScene(m_counting.handle());
  });
}

PierceStructure::PierceStructure(EmbreeDevice& device, std::vector<nvcluster_AABB> boxes) : m_boxes(std::move(boxes))
{
  m_stats = timedBuild(device, "building the pierce structure", [&] {
    m_scene          = EmbreeScene(rtcNewScene(device.handle()));
    RTCGeometry user = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(user, unsigned(m_boxes.size()));
    setCallbackData(user, &m_boxes);
    rtcSetGeometryBoundsFunction(user, &pierceBounds, nullptr);
    rtcSetGeometryIntersectFunction(user, &pierceIntersect);
    rtcSetGeometryOccludedFunction(user, [](const RTCOccludedFunctionNArguments*) {});
    rtcCommitGeometry(user);
    rtcAttachGeometry(m_scene.handle(), user);
    rtcReleaseGeometry(user);
    rtcCommitScene(m_scene.handle());
  });
}

uint32_t PierceStructure::count(const RayCount& ray, uint64_t* perBox) const
{
  const Segment& segment = ray.tested;
  uint32_t       count   = 0;
  if(segment.tnear <= segment.tend)
  {
    // The ray covers the segment and a little more; pierces() trims it back.
    const float   tfar = segment.tend + std::fabs(segment.tend) * 1e-4f + 1e-30f;
    RTCRayHit     rh   = makeRayHit(segment.origin, segment.direction, 0.0f, std::min(tfar, 3.4e38f));
    PierceContext ctx;
    rtcInitIntersectContext(&ctx.context);
    ctx.segment = &segment;
    ctx.boxes   = &m_boxes;
    ctx.perBox  = perBox;
    rtcIntersect1(m_scene.handle(), &ctx.context, &rh);
    count = ctx.count;
  }
  const uint32_t share = hitBoxShare(ray, m_boxes);
  if(share)
    tallyOne(perBox, ray.hitBox);
  return count + share;
}

}  // namespace clusterlab
