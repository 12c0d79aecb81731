// The .clu file format (little-endian): "CLU1", uint32 clusterCount, uint32
// itemCount, clusterCount (offset, count) pairs, itemCount triangle ids. A
// clustering made elsewhere comes in this way (`--clusters`), and
// `--export-clusters` writes it. No Embree: the fuzz target of the reader
// links it alone.
#pragma once

#include "cluster/clustering.hpp"

#include <string>

namespace clusterlab {

void writeClu(const std::string& path, const Clustering& clustering);
// Checks that `path` is a readable .clu file whose size matches its header,
// without reading the clustering; throws std::runtime_error.
void checkCluFile(const std::string& path);
// The clustering of `path` for a scene of `triangleCount` triangles, checked
// by validateClustering; throws std::runtime_error with a one-line reason
// that starts with the path.
Clustering readClu(const std::string& path, uint32_t triangleCount);

}  // namespace clusterlab
