// clusterlib's clustering of triangles with the harness's knobs: the one
// place that turns ClusterSettings into an nvcluster_Config and calls the C
// API, so the command's "clusterlib" method and the Python module
// (python/) make the same clusters, byte for byte.
#pragma once

#include "cluster/clustering.hpp"
#include "cluster/knobs.hpp"
#include "scene/mesh.hpp"

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <span>
#include <stdexcept>

namespace clusterlab {

// A result other than NVCLUSTER_SUCCESS; what() is "clusterlib: " and the
// result's name (nvclusterResultString).
class ClusterlibError : public std::runtime_error
{
public:
  explicit ClusterlibError(nvcluster_Result result);
  nvcluster_Result result() const { return m_result; }

private:
  nvcluster_Result m_result;
};

// The knobs as clusterlib's config (maxVertices 0: no limit).
nvcluster_Config nvclusterConfig(const ClusterSettings& settings);

// Clusters `input` as one segment with a context of its own (worker threads
// when `parallel`). Throws ClusterlibError.
Clustering clusterlibBuild(const nvcluster_Input& input, const nvcluster_Config& config, bool parallel);

// Clusters triangles: `items` their boxes and centroids (triangleItems),
// `indices` 3 vertex indices per triangle, each below `vertexCount`; read
// only for an adjacency or a vertex limit. Throws ClusterlibError.
Clustering clusterTriangles(const ClusterItems& items, std::span<const uint32_t> indices, uint32_t vertexCount,
                            const ClusterSettings& settings, bool parallel);

}  // namespace clusterlab
