// .clu files: a round trip, and the files readClu refuses.
#include "cluster/methods.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <stdexcept>

using namespace clusterlab;
using namespace clusterlab::test;
namespace fs = std::filesystem;

TEST(CluFiles, RoundTripAndBadFiles)
{
  const TriangleMesh mesh  = makeCity(5000);
  const ClusterItems items = triangleItems(mesh);
  double             s     = 0;
  const Clustering   c     = makeClustering("morton", mesh, items, ClusterSettings{}, true, s);
  const std::string  path  = scratch("c.clu").string();
  writeClu(path, c);
  const Clustering back = readClu(path, uint32_t(mesh.triangles.size()));
  EXPECT_EQ(back.items, c.items);
  ASSERT_EQ(back.ranges.size(), c.ranges.size());
  EXPECT_THROW(readClu(path, uint32_t(mesh.triangles.size()) + 1), std::runtime_error);
  // Truncated, and a duplicated triangle.
  std::ifstream in(path, std::ios::binary);
  std::string   bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(scratch("t.clu"), std::ios::binary) << bytes.substr(0, bytes.size() - 4);
  EXPECT_THROW(readClu(scratch("t.clu").string(), uint32_t(mesh.triangles.size())), std::runtime_error);
  std::string dup = bytes;
  std::memcpy(&dup[dup.size() - 4], &dup[dup.size() - 8], 4);
  std::ofstream(scratch("d.clu"), std::ios::binary) << dup;
  EXPECT_THROW(readClu(scratch("d.clu").string(), uint32_t(mesh.triangles.size())), std::runtime_error);
}

// Found by clu_fuzz: a .clu file whose clusters are wrong (a triangle twice,
// an empty cluster) was refused with "clustering 'file': ...", which did not
// say which file; every refusal now starts with the path.
TEST(CluFiles, EveryRefusalNamesTheFile)
{
  const std::string path    = scratch("named.clu").string();
  const auto        refusal = [&](const std::string& bytes, uint32_t triangles) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    try
    {
      readClu(path, triangles);
    }
    catch(const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const auto u32 = [](uint32_t v) { return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; };
  // Two clusters of one triangle each, both triangle 0.
  EXPECT_EQ(refusal("CLU1" + u32(2) + u32(2) + u32(0) + u32(1) + u32(1) + u32(1) + u32(0) + u32(0), 2),
            path + ": clustering 'file': triangle 0 is out of range or in two clusters");
  // An empty cluster.
  EXPECT_EQ(refusal("CLU1" + u32(1) + u32(1) + u32(0) + u32(0) + u32(0), 1),
            path + ": clustering 'file': a cluster range is empty or outside the items");
  EXPECT_EQ(refusal("CLU2", 1), path + ": not a .clu file (no CLU1 header)");
  EXPECT_EQ(refusal("CLU1" + u32(1) + u32(1) + u32(0) + u32(1) + u32(0), 1), "accepted");
}
