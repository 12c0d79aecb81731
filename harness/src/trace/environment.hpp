// What a run records about where it ran, so it can be reproduced.
#pragma once

#include <string>

namespace clusterlab {

// What Embree chooses with a device configuration, found by a probe device of
// that configuration with verbose output (Embree 3 has no property to query):
// `isa` is the best instruction set both the device's enabled targets and
// the library's build support ("sse2", "sse4.2", "avx", "avx2", "avx512"),
// `kernel` the single-ray triangle kernel a committed scene gets (for example
// "avx2::BVH8Triangle4Intersector1Moeller": its prefix is the traversal's
// ISA, BVH4 or BVH8 the tree's width). "unknown" when the output has no such
// line.
struct EmbreeChoice
{
  std::string isa, kernel;
};
EmbreeChoice probeEmbree(const std::string& config);

struct Environment
{
  std::string cpu;
  int         hardwareThreads = 0;
  std::string cpus;  // the CPUs the run may use, "0,1" (base/cpu_pin.hpp: --pin narrows them)
  std::string embree;
  std::string embreeIsa;     // what Embree chose with the run's configuration (probeEmbree)
  std::string embreeKernel;  // its single-ray triangle kernel, which names the BVH width
  std::string compiler;
  std::string gitCommit;         // of the build (git rev-parse HEAD when it was built), or "unknown"
  bool        gitDirty = false;  // tracked files differed from that commit
  std::string version;
};

// `embreeConfig` is the run's --embree-config: the ISA Embree chooses with it.
Environment currentEnvironment(const std::string& embreeConfig);

}  // namespace clusterlab
