// Clustering methods: clusterlib with every knob, and the baselines, all with
// the same output (ranges over a permutation of triangle ids); the .clu file
// format; and the validation every clustering passes before it is used.
#pragma once

#include "embree_layer.hpp"
#include "mesh.hpp"

#include <string>
#include <vector>

namespace clusterlab {

struct ClusterSettings
{
  uint32_t    minSize           = 32;
  uint32_t    maxSize           = 128;
  float       underfill         = 0.1f;
  float       overlap           = 0.1f;
  uint32_t    presplit          = 0;
  uint32_t    maxVertices       = 0;  // 0: no limit
  float       underfillVertices = 0.0f;
  std::string adjacency         = "none";  // none, edges, vertices
};

// The methods `--method` takes; "flat" means no clusters (the reference).
const std::vector<std::string>& clusteringMethods();
bool                            isClusteringMethod(const std::string& name);

// Makes a clustering of the mesh's triangles; throws std::runtime_error with
// a one-line reason. `seconds` receives the clustering time.
//   clusterlib  nvcluster with the settings
//   index       consecutive chunks of maxSize triangles in file order
//   morton      chunks of maxSize after a Morton-code sort of the centroids
//   random      chunks of maxSize of a shuffled order (fixed seed)
//   meshopt     meshoptimizer's greedy meshopt_buildMeshlets (maxSize
//               triangles rounded down to a multiple of 4, at most 512;
//               maxVertices or 255 vertices)
Clustering makeClustering(const std::string& method, const TriangleMesh& mesh, const ClusterItems& items,
                          const ClusterSettings& settings, bool parallel, double& seconds);

// Each triangle in exactly one cluster, no empty cluster, and (when
// maxSize != 0) no cluster above maxSize. Throws std::runtime_error.
void validateClustering(const Clustering& clustering, uint32_t triangleCount, uint32_t maxSize);

// The .clu format (little-endian): "CLU1", uint32 clusterCount, uint32
// itemCount, clusterCount (offset, count) pairs, itemCount triangle ids.
void       writeClu(const std::string& path, const Clustering& clustering);
Clustering readClu(const std::string& path, uint32_t triangleCount);

}  // namespace clusterlab
