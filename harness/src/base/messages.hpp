// How the harness words what it tells the user, in one place: warnings are
// collected by the checks and stages and printed by whoever runs them.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace clusterlab {

// "clusterlab: warning: TEXT", a line each.
inline void printWarnings(std::ostream& err, const std::vector<std::string>& warnings)
{
  for(const std::string& w : warnings)
    err << "clusterlab: warning: " << w << "\n";
  err.flush();
}

}  // namespace clusterlab
