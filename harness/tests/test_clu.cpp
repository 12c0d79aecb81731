// .clu files: a round trip, and the files readClu refuses.
#include "methods.hpp"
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
