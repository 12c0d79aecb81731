// Clustering methods as one table: clusterlib with every knob, the
// baselines, a clustering read from a .clu file and flat (no clusters, the
// reference). Every method gives the same output (ranges over a permutation
// of triangle ids). The .clu format is clu_file.hpp's, the validation every
// clustering passes clustering.hpp's.
#pragma once

#include "cluster/clu_file.hpp"
#include "cluster/clustering.hpp"
#include "cluster/clusterlib_input.hpp"
#include "cluster/knobs.hpp"
#include "scene/mesh.hpp"

#include <string>
#include <variant>
#include <vector>

namespace clusterlab {

// The largest cluster a method makes with given settings; 0: no bound.
struct ClusterLimits
{
  uint32_t triangles = 0;
  uint32_t vertices  = 0;
};

// What a method is given to make a clustering.
struct MethodInput
{
  const TriangleMesh&    mesh;
  const ClusterItems&    items;
  const ClusterSettings& settings;
  const std::string&     clustersFile;  // the .clu that "file" reads
  bool                   parallel = true;
};

struct ClusteringMethod
{
  std::string name;
  const char* description;
  // "file": the clustering comes from --clusters, so --method does not offer
  // it, the time to read it is not clustering time, and the run records the
  // file it came from.
  bool readsClusters;
  // Whether config() records the settings the method was given, so that
  // they can be read back from it (setKnob of each value): false for meshopt,
  // which records the sizes meshoptimizer was given instead (a --max-size of
  // 130 as 128).
  bool configIsSettings;
  // Makes the clustering; throws std::runtime_error with a one-line reason.
  // Null for flat, which has no clusters.
  Clustering (*make)(const MethodInput& input);
  ClusterLimits (*limits)(const ClusterSettings& settings);
  std::vector<ConfigValue> (*config)(const ClusterSettings& settings);
};

// The settings a run was made with, read back from the configs its methods
// recorded (`configs[i]` of `methods[i]`): those of the method whose config
// records the most knobs as given (clusterlib records them all), over
// `settings`; a method that records what it used (meshopt) only when no
// other one does. Throws std::runtime_error naming the missing key when the
// chosen config lacks one of the method's own knobs.
ClusterSettings settingsFromConfigs(const std::vector<const ClusteringMethod*>&  methods,
                                    const std::vector<std::vector<ConfigValue>>& configs, ClusterSettings settings);

// The methods of the table (methods.cpp), in its order:
//   clusterlib  nvcluster with the settings
//   index       consecutive chunks of maxSize triangles in file order
//   morton      chunks of maxSize after a Morton-code sort of the centroids
//   random      chunks of maxSize of a shuffled order (fixed seed)
//   meshopt     meshoptimizer's greedy meshopt_buildMeshlets (maxSize
//               triangles rounded down to a multiple of 4, at most 512;
//               maxVertices or 255 vertices, at most 255; run.json records
//               the sizes used; a maxSize below 4 is refused)
//   flat        no clusters: the reference
//   file        the clustering of a .clu file
// The entry of that name, or null.
const ClusteringMethod* findMethod(const std::string& name);
// The names --method takes, comma-separated, in the table's order.
std::string listedMethodNames();

// "" when `method` can keep its clusters within the settings' sizes, else
// why not (meshopt with a maxSize below 4).
std::string cannotHonour(const ClusteringMethod& method, const ClusterSettings& settings);

// Makes a clustering with a method of the table (not flat); `seconds`
// receives the clustering time (0 for a method that is not timed). Throws
// std::runtime_error with a one-line reason.
Clustering makeClustering(const ClusteringMethod& method, const MethodInput& input, double& seconds);
// The same by name, in parallel, for methods that read no file.
Clustering makeClustering(const std::string& method, const TriangleMesh& mesh, const ClusterItems& items,
                          const ClusterSettings& settings, bool parallel, double& seconds);

}  // namespace clusterlab
