// The scenes shared between projects on this machine (../shared/scenes,
// beside the repository), which tests and benchmarks use when present.
#pragma once

#include <string>

namespace clusterlab {

// The path of ../shared/scenes/NAME.glb, looked for beside the source tree
// and then beside the working folder; empty when neither has it.
std::string sharedScenePath(const std::string& name);

}  // namespace clusterlab
