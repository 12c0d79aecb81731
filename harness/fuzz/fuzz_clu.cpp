// libFuzzer target: the bytes as a .clu file, checked up front
// (checkCluFile, as a run does before any work) and read (readClu) for a
// scene with as many triangles as the header's item count, and one more.
#include "cluster/clu_file.hpp"
#include "fuzz_files.hpp"

#include <stdexcept>
#include <vector>

namespace {

using clusterlab::fuzz::require;

// What readClu promises on success, checked independently of
// validateClustering: every range non-empty and inside the items, and every
// triangle in exactly one cluster.
void requireClusteringGuarantees(const clusterlab::Clustering& c, uint32_t triangleCount)
{
  require(c.items.size() == triangleCount, "one item per triangle");
  std::vector<uint32_t> clusterOf(triangleCount, 0);
  uint64_t              covered = 0;
  for(const nvcluster_Range& r : c.ranges)
  {
    require(r.count > 0 && uint64_t(r.offset) + r.count <= c.items.size(), "ranges are non-empty and inside");
    covered += r.count;
  }
  require(covered == triangleCount, "the ranges cover every item once");
  for(uint32_t t : c.items)
  {
    require(t < triangleCount, "every item is a triangle of the scene");
    require(++clusterOf[t] == 1, "no triangle is in two clusters");
  }
}

// The header's item count, or 0 for a file too short to have one.
uint32_t headerItems(const uint8_t* data, size_t size)
{
  if(size < 12)
    return 0;
  return uint32_t(data[8]) | uint32_t(data[9]) << 8 | uint32_t(data[10]) << 16 | uint32_t(data[11]) << 24;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  using namespace clusterlab;
  const std::string path  = fuzz::writeFuzzFile("clusters.clu", data, size);
  bool              valid = true;
  try
  {
    checkCluFile(path);
  }
  catch(const std::runtime_error& e)
  {
    fuzz::requireClearMessage(e.what(), path, data, size);
    valid = false;
  }
  const uint32_t items = headerItems(data, size);
  for(uint32_t triangles : {items, items + 1})
  {
    try
    {
      const Clustering c = readClu(path, triangles);
      require(valid, "readClu accepts only what checkCluFile accepts");
      requireClusteringGuarantees(c, triangles);
    }
    catch(const std::runtime_error& e)
    {
      fuzz::requireClearMessage(e.what(), path, data, size);
    }
  }
  return 0;
}
