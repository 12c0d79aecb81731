/*
 * clusterlib: the nvcluster C API, version 2.
 *
 * Source-compatible with nv_cluster_builder's nvcluster.h (NVCLUSTER_VERSION 2):
 * the same types, field order, defaults, result codes and functions. Codes that
 * clusterlib adds come after the last code of the original, so no value changes.
 *
 * Valid C99 and C++20. C++ builds get default member values through
 * NVCLUSTER_DEFAULT(x), which expands to `= x` in C++ and to nothing in C.
 *
 * Usage:
 *   1. nvclusterGetRequirements() (or ...Segmented()) gives an upper bound of the
 *      cluster count; it always suffices.
 *   2. Allocate nvcluster_OutputClusters: clusterCount ranges, itemCount items.
 *   3. nvclusterBuild() (or ...Segmented()) writes the clusters and replaces
 *      clusterCount and itemCount with the counts written.
 *   4. Shrink the allocation to what was written.
 * nvcluster_storage.hpp does these steps with std::vector storage.
 */
/* The contract keeps its hand layout (field, then its default) so that it
   reads line by line beside the original; clang-format leaves it alone. */
/* clang-format off */
#ifndef NVCLUSTER_NVCLUSTER_H
#define NVCLUSTER_NVCLUSTER_H

#define NVCLUSTER_VERSION 2

#include <float.h>
#include <limits.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(NVCLUSTER_BUILDER_SHARED)
#if defined(_MSC_VER)
#if defined(NVCLUSTER_BUILDER_COMPILING)
#define NVCLUSTER_API __declspec(dllexport)
#else
#define NVCLUSTER_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define NVCLUSTER_API __attribute__((visibility("default")))
#else
#define NVCLUSTER_API
#endif
#else
#define NVCLUSTER_API
#endif

#ifdef __cplusplus
#define NVCLUSTER_DEFAULT(x) = x
#define NVCLUSTER_NULL nullptr
#else
#define NVCLUSTER_DEFAULT(x)
#define NVCLUSTER_NULL 0
#endif

/* A bool of fixed size for C and C++ alike. */
typedef uint8_t nvcluster_Bool;
#define NVCLUSTER_TRUE ((nvcluster_Bool)1u)
#define NVCLUSTER_FALSE ((nvcluster_Bool)0u)

typedef enum nvcluster_Result
{
  NVCLUSTER_SUCCESS = 0,
  NVCLUSTER_ERROR_CONTEXT_VERSION_MISMATCH,
  NVCLUSTER_ERROR_INVALID_CONFIG_CLUSTER_SIZES,
  NVCLUSTER_ERROR_MISSING_SPATIAL_BOUNDING_BOXES,
  NVCLUSTER_ERROR_MISSING_SPATIAL_CENTROIDS,
  NVCLUSTER_ERROR_INVALID_OUTPUT_ITEM_INDICES_SIZE,
  NVCLUSTER_ERROR_SPATIAL_AND_CONNECTIONS_ITEM_COUNT_MISMATCH,
  NVCLUSTER_ERROR_SEGMENT_AND_ITEM_COUNT_CONTRADICTION,
  NVCLUSTER_ERROR_SEGMENT_COUNT_MISMATCH,
  NVCLUSTER_ERROR_MAX_CLUSTER_VERTICES_WITHOUT_CONNECTION_BITS,
  NVCLUSTER_ERROR_MAX_VERTICES_LESS_THAN_ITEM_VERTICES,
  NVCLUSTER_ERROR_NO_CONNECTION_ATTRIBUTES,
  NVCLUSTER_ERROR_ITEM_VERTEX_COUNT_OVERFLOW,
  NVCLUSTER_ERROR_BOTH_CONNECTIONS_AND_VERTICES_PROVIDED,
  NVCLUSTER_ERROR_BOTH_CONNECTIONS_AND_VERTEX_COUNT_PROVIDED,
  NVCLUSTER_ERROR_ITEM_VERTICES_WITHOUT_PER_ITEM_VERTEX_COUNT,
  NVCLUSTER_ERROR_ITEM_VERTICES_WITHOUT_VERTEX_COUNT,
  NVCLUSTER_ERROR_NULL_INPUT,
  NVCLUSTER_ERROR_NULL_CONTEXT,
  NVCLUSTER_ERROR_NULL_OUTPUT,
  /* A library bug if ever returned: more undersized clusters than allowed. */
  NVCLUSTER_ERROR_INTERNAL_MULTIPLE_UNDERFLOW,

  /* clusterlib's own codes, appended so that the values above never change. */

  /* A box or centroid coordinate is NaN or infinite. */
  NVCLUSTER_ERROR_NON_FINITE_INPUT,
  /* A bounding box has bboxMin > bboxMax on some axis. */
  NVCLUSTER_ERROR_INVERTED_BOUNDING_BOX,
  /* outputClusters->clusterCount is smaller than the clusters the build made;
     nothing was written to clusterItemRanges. Size it with GetRequirements. */
  NVCLUSTER_ERROR_OUTPUT_CLUSTER_CAPACITY_TOO_SMALL,
  /* Two segments of nvclusterBuildSegmented() share items. */
  NVCLUSTER_ERROR_OVERLAPPING_SEGMENTS,
  /* An itemConnectionRanges entry reaches past connectionCount. */
  NVCLUSTER_ERROR_CONNECTION_RANGE_OUT_OF_BOUNDS,
  /* A connectionTargetItems entry is not below itemCount. */
  NVCLUSTER_ERROR_CONNECTION_TARGET_OUT_OF_BOUNDS,
  /* An itemVertices entry is not below vertexCount. */
  NVCLUSTER_ERROR_ITEM_VERTEX_OUT_OF_BOUNDS,
  /* The item or connection counts would overflow the library's scratch sizes. */
  NVCLUSTER_ERROR_INPUT_TOO_LARGE,
  /* A connection weight is negative or not finite. */
  NVCLUSTER_ERROR_INVALID_CONNECTION_WEIGHT,
  /* The library could not allocate its scratch memory. */
  NVCLUSTER_ERROR_OUT_OF_MEMORY,
  /* costUnderfill, costOverlap or costUnderfillVertices is negative or not
     finite. */
  NVCLUSTER_ERROR_INVALID_COST,
} nvcluster_Result;

typedef struct nvcluster_Vec3f
{
  float x NVCLUSTER_DEFAULT(0.0f);
  float y NVCLUSTER_DEFAULT(0.0f);
  float z NVCLUSTER_DEFAULT(0.0f);
} nvcluster_Vec3f;

#define nvcluster_defaultVec3f() {0.0f, 0.0f, 0.0f}

/* Axis-aligned bounding box; empty (min > max) by default. */
typedef struct nvcluster_AABB
{
#ifdef __cplusplus
  float bboxMin[3] = {FLT_MAX, FLT_MAX, FLT_MAX};
  float bboxMax[3] = {-FLT_MAX, -FLT_MAX, -FLT_MAX};
#else
  float bboxMin[3];
  float bboxMax[3];
#endif
} nvcluster_AABB;

#define nvcluster_defaultAABB() {{FLT_MAX, FLT_MAX, FLT_MAX}, {-FLT_MAX, -FLT_MAX, -FLT_MAX}}

/* A sub-range [offset, offset + count) of an array. */
typedef struct nvcluster_Range
{
  uint32_t offset NVCLUSTER_DEFAULT(0u);
  uint32_t count NVCLUSTER_DEFAULT(0u);
} nvcluster_Range;

#define nvcluster_defaultRange() {0u, 0u}

/* The clustering knobs. */
typedef struct nvcluster_Config
{
  /* Minimum items per cluster, >= 1. At most one cluster per segment may be
     smaller, when the segment's item count cannot be cut into [min, max] pieces.
     Ignored under an active vertex limit. */
  uint32_t minClusterSize NVCLUSTER_DEFAULT(1u);

  /* Maximum items per cluster, >= minClusterSize. Always respected. */
  uint32_t maxClusterSize NVCLUSTER_DEFAULT(~0u);

  /* Maximum unique vertices per cluster; needs connectionVertexBits or
     itemVertices. ~0u or 0u: no limit. An active limit makes minClusterSize
     ignored. */
  uint32_t maxClusterVertices NVCLUSTER_DEFAULT(~0u);

  /* Cost of each missing item in a cluster, in units of an item spanning the
     whole node's box, [0, 1]. Favours full clusters. */
  float costUnderfill NVCLUSTER_DEFAULT(0.1f);

  /* Cost of the overlap of the two children's boxes, [0, 1]. */
  float costOverlap NVCLUSTER_DEFAULT(0.1f);

  /* Cost of each missing vertex under a vertex limit, [0, 1]. Needs an active
     maxClusterVertices; replaces costUnderfill where the vertex limit binds. */
  float costUnderfillVertices NVCLUSTER_DEFAULT(0.0f);

  /* Vertices per item: 3 for triangles, 4 for quads; at most 8, the bits of
     nvcluster_VertexBits. */
  uint32_t itemVertexCount NVCLUSTER_DEFAULT(3u);

  /* If nonzero, segments of at least max(preSplitThreshold, 2 * maxClusterSize)
     items are first cut in half along the longest side of their centroid
     bounds, recursively, before clustering: faster on very large inputs.
     clusterlib cuts at the position nearest the middle that keeps both halves
     cuttable into [min, max] clusters. 0: off. */
  uint32_t preSplitThreshold NVCLUSTER_DEFAULT(0u);
} nvcluster_Config;

/* Every field, in order; the same in C and C++. */
#define nvcluster_defaultConfig() {1u, ~0u, ~0u, 0.1f, 0.1f, 0.0f, 3u, 0u}

/* Per connection: bit i is set when this item's local vertex i is shared
   through that connection. Not symmetric: the other item names the same
   vertices with its own bits.

      2 _______            triangle A, local vertices 0, 1, 2
       |\      |           connections of A:
       | \  C  |             target  B      C      D
       |  \    |             bits    0b011  0b110  0b101
     D | A \   |
       |    \  |
       0_____\1
        \  B |
         \   |
          \  |
           \ |
            \|                                                              */
typedef uint8_t nvcluster_VertexBits;

typedef struct nvcluster_Input
{
  /* Required: one box and one centroid per item, all finite, min <= max. */
  const nvcluster_AABB* itemBoundingBoxes NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  const nvcluster_Vec3f* itemCentroids NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  uint32_t itemCount NVCLUSTER_DEFAULT(0u);

  /* Optional connectivity. Give every connection in both directions (A to B
     and B to A) with equal weights. itemConnectionRanges[i] selects item i's
     connections from connectionTargetItems (and the parallel weights and
     bits). */
  const nvcluster_Range* itemConnectionRanges NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  const uint32_t* connectionTargetItems NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  /* Optional: weight per connection, >= 0; adds a ratio-cut cost. */
  const float* connectionWeights NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  /* Optional: vertex bits per connection, for maxClusterVertices. */
  const nvcluster_VertexBits* connectionVertexBits NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  uint32_t connectionCount NVCLUSTER_DEFAULT(0u);

  /* Optional shortcut for a vertex limit, instead of connections:
     itemVertices[item * itemVertexCount + i] is item's vertex i, < vertexCount.
     Items sharing a vertex become neighbours. */
  const uint32_t* itemVertices NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  uint32_t vertexCount NVCLUSTER_DEFAULT(0u);
} nvcluster_Input;

/* Ranges of items clustered independently. They must not overlap; items outside
   every segment keep their place in the output items array and belong to no
   cluster. */
typedef struct nvcluster_Segments
{
  const nvcluster_Range* segmentItemRanges NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  uint32_t segmentCount NVCLUSTER_DEFAULT(0u);
} nvcluster_Segments;

typedef struct nvcluster_Counts
{
  uint32_t clusterCount NVCLUSTER_DEFAULT(0u);
} nvcluster_Counts;

typedef struct nvcluster_OutputClusters
{
  /* Cluster c is items[clusterItemRanges[c].offset ...][count]. */
  nvcluster_Range* clusterItemRanges NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  /* A permutation of the input item indices. */
  uint32_t* items NVCLUSTER_DEFAULT(NVCLUSTER_NULL);
  /* In: capacity of clusterItemRanges. Out: clusters written. */
  uint32_t clusterCount NVCLUSTER_DEFAULT(0u);
  /* In: capacity of items, must equal the input itemCount. Out: items written. */
  uint32_t itemCount NVCLUSTER_DEFAULT(0u);
} nvcluster_OutputClusters;

struct nvcluster_Context_t;
typedef struct nvcluster_Context_t* nvcluster_Context;

typedef struct nvcluster_ContextCreateInfo
{
  /* Must be NVCLUSTER_VERSION. */
  uint32_t version NVCLUSTER_DEFAULT(NVCLUSTER_VERSION);
  /* NVCLUSTER_TRUE: use worker threads (TBB). NVCLUSTER_FALSE: run on the
     calling thread only. The output is byte-identical either way. */
  nvcluster_Bool parallelize NVCLUSTER_DEFAULT(NVCLUSTER_TRUE);
} nvcluster_ContextCreateInfo;

#define nvcluster_defaultContextCreateInfo() {NVCLUSTER_VERSION, NVCLUSTER_TRUE}

/* The bound of the cluster count for itemCount items:
   min(n, ceil(n / minClusterSize) + (preSplitThreshold ? ceil(n / preSplitThreshold) : 0)),
   or n under an active vertex limit. */
NVCLUSTER_API nvcluster_Result nvclusterGetRequirements(nvcluster_Context context,
                                                        const nvcluster_Config* config,
                                                        uint32_t itemCount,
                                                        nvcluster_Counts* outputRequiredCounts);

/* Clusters all items as one segment. */
NVCLUSTER_API nvcluster_Result nvclusterBuild(nvcluster_Context context,
                                              const nvcluster_Config* config,
                                              const nvcluster_Input* input,
                                              nvcluster_OutputClusters* outputClusters);

/* The sum of the per-segment bounds. */
NVCLUSTER_API nvcluster_Result nvclusterGetRequirementsSegmented(nvcluster_Context context,
                                                                 const nvcluster_Config* config,
                                                                 uint32_t itemCount,
                                                                 const nvcluster_Segments* segments,
                                                                 nvcluster_Counts* outputRequiredCounts);

/* Clusters each segment independently. clusterSegments must hold segmentCount
   ranges: clusterSegments[s] receives segment s's range in clusterItemRanges. */
NVCLUSTER_API nvcluster_Result nvclusterBuildSegmented(nvcluster_Context context,
                                                       const nvcluster_Config* config,
                                                       const nvcluster_Input* input,
                                                       const nvcluster_Segments* segments,
                                                       nvcluster_OutputClusters* outputClusters,
                                                       nvcluster_Range* clusterSegments);

NVCLUSTER_API uint32_t nvclusterVersion(void);
NVCLUSTER_API nvcluster_Result nvclusterCreateContext(const nvcluster_ContextCreateInfo* info,
                                                      nvcluster_Context* context);
NVCLUSTER_API nvcluster_Result nvclusterDestroyContext(nvcluster_Context context);
/* "SUCCESS", the full NVCLUSTER_ERROR_... name, or a fixed string for unknown values. */
NVCLUSTER_API const char* nvclusterResultString(nvcluster_Result result);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* NVCLUSTER_NVCLUSTER_H */
/* clang-format on */
