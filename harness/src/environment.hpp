// What a run records about where it ran, so it can be reproduced.
#pragma once

#include <string>

namespace clusterlab {

struct Environment
{
  std::string cpu;
  int         hardwareThreads = 0;
  std::string embree;
  std::string compiler;
  std::string gitCommit;
  std::string version;
};

Environment currentEnvironment();

}  // namespace clusterlab
