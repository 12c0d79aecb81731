#include "cluster/clustering.hpp"

#include <stdexcept>

namespace clusterlab {

void validateClustering(const Clustering& c, uint32_t triangleCount, uint32_t maxSize)
{
  const std::string who = "clustering '" + c.method + "': ";
  if(c.items.size() != triangleCount)
    throw std::runtime_error(who + std::to_string(c.items.size()) + " items for " + std::to_string(triangleCount) +
                             " triangles");
  std::vector<uint8_t> seen(triangleCount, 0);
  uint64_t             covered = 0;
  for(const nvcluster_Range& r : c.ranges)
  {
    if(r.count == 0 || uint64_t(r.offset) + r.count > c.items.size())
      throw std::runtime_error(who + "a cluster range is empty or outside the items");
    if(maxSize != 0 && r.count > maxSize)
      throw std::runtime_error(who + "a cluster of " + std::to_string(r.count) + " triangles exceeds " +
                               std::to_string(maxSize));
    for(uint32_t k = r.offset; k < r.offset + r.count; ++k)
    {
      const uint32_t t = c.items[k];
      if(t >= triangleCount || seen[t]++)
        throw std::runtime_error(who + "triangle " + std::to_string(t) + " is out of range or in two clusters");
    }
    covered += r.count;
  }
  if(covered != triangleCount)
    throw std::runtime_error(who + std::to_string(triangleCount - covered) + " triangles are in no cluster");
}

}  // namespace clusterlab
