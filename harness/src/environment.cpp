#include "environment.hpp"

#include "embree_layer.hpp"

#include <fstream>
#include <thread>

#ifndef CLUSTERLAB_GIT_COMMIT
#define CLUSTERLAB_GIT_COMMIT "unknown"
#endif
#ifndef CLUSTERLAB_VERSION
#define CLUSTERLAB_VERSION "unknown"
#endif

namespace clusterlab {

Environment currentEnvironment(const std::string& embreeConfig)
{
  Environment   e;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for(std::string line; std::getline(cpuinfo, line);)
    if(line.rfind("model name", 0) == 0)
    {
      e.cpu = line.substr(line.find(':') + 2);
      break;
    }
  e.hardwareThreads         = int(std::thread::hardware_concurrency());
  e.embree                  = embreeVersion();
  const EmbreeChoice choice = probeEmbree(embreeConfig);
  e.embreeIsa               = choice.isa;
  e.embreeKernel            = choice.kernel;
#if defined(__clang__)
  e.compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
  e.compiler = "gcc " __VERSION__;
#else
  e.compiler = "unknown";
#endif
  e.gitCommit = CLUSTERLAB_GIT_COMMIT;
  e.version   = CLUSTERLAB_VERSION;
  return e;
}

}  // namespace clusterlab
