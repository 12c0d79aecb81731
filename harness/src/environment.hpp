// What a run records about where it ran, so it can be reproduced.
#pragma once

#include <string>

namespace clusterlab {

struct Environment
{
  std::string cpu;
  int         hardwareThreads = 0;
  std::string embree;
  std::string embreeIsa;     // what Embree chose with the run's configuration (probeEmbree)
  std::string embreeKernel;  // its single-ray triangle kernel, which names the BVH width
  std::string compiler;
  std::string gitCommit;
  std::string version;
};

// `embreeConfig` is the run's --embree-config: the ISA Embree chooses with it.
Environment currentEnvironment(const std::string& embreeConfig);

}  // namespace clusterlab
