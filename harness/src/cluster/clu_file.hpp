// The .clu file format (little-endian; doc/clu-format.md byte by byte, with
// a Python writer): "CLU1", uint32 clusterCount, uint32 itemCount,
// clusterCount (offset, count) pairs, itemCount triangle ids. A clustering
// made elsewhere comes in this way (`--clusters NAME=FILE`), and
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
// The content hash a run records of a .clu file, "fnv1a64:" and 16 hex
// digits of the 64-bit FNV-1a of its bytes: compare matches a clustering
// across runs by its name and this, wherever the file lies. An identity,
// not a defence against a forged file. Throws when it cannot be read.
std::string cluFileHash(const std::string& path);

}  // namespace clusterlab
