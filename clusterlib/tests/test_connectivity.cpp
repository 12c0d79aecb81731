// Connectivity: weighted adjacency (ratio cut) and vertex limits.
#include "../src/connectivity.hpp"
#include "test_util.hpp"

#include <nvcluster/nvcluster_connections.hpp>

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

using namespace test;

namespace {

// User-given connectivity, in both directions.
struct Graph
{
  std::vector<nvcluster_Range>      ranges;
  std::vector<uint32_t>             targets;
  std::vector<float>                weights;
  std::vector<nvcluster_VertexBits> bits;

  // edges[i] = {(target, weight, bits of i's side)}
  explicit Graph(const std::vector<std::vector<std::tuple<uint32_t, float, uint8_t>>>& edges)
  {
    for(const auto& list : edges)
    {
      ranges.push_back({uint32_t(targets.size()), uint32_t(list.size())});
      for(auto [t, w, b] : list)
      {
        targets.push_back(t);
        weights.push_back(w);
        bits.push_back(b);
      }
    }
  }
  void attach(nvcluster_Input& input, bool withWeights, bool withBits) const
  {
    input.itemConnectionRanges  = ranges.data();
    input.connectionTargetItems = targets.data();
    input.connectionWeights     = withWeights ? weights.data() : nullptr;
    input.connectionVertexBits  = withBits ? bits.data() : nullptr;
    input.connectionCount       = uint32_t(targets.size());
  }
};

}  // namespace

TEST(Connectivity, HeavyWeightsOverrideTheSpatialSplit)
{
  // The 2x2 layout of Clusters.Simple2x2: A(0,0) B(10,0) C(0,1) D(10,1), unit
  // boxes. Spatially the x cut {A,C} | {B,D} wins (SAH 20 against 92 for the
  // y cut). Weights of 10 on A-B and C-D make the x cut pay a ratio cut of
  // 20 * (1/2 + 1/2) * 4^2 = 320, so the y cut {A,B} | {C,D} wins instead.
  Items items;
  items.add(box({0, 0, 0}, {1, 1, 1}));
  items.add(box({10, 0, 0}, {11, 1, 1}));
  items.add(box({0, 1, 0}, {1, 2, 1}));
  items.add(box({10, 1, 0}, {11, 2, 1}));
  const Graph                     graph({{{1, 10.0f, 0}}, {{0, 10.0f, 0}}, {{3, 10.0f, 0}}, {{2, 10.0f, 0}}});
  nvcluster_Input                 input   = items.input();
  const nvcluster::ClusterStorage spatial = cluster(input, makeConfig(2, 2));
  EXPECT_EQ(spatial.items, (std::vector<uint32_t>{0, 2, 1, 3}));
  graph.attach(input, true, false);
  const nvcluster::ClusterStorage connected = cluster(input, makeConfig(2, 2));
  ASSERT_EQ(connected.clusterItemRanges.size(), 2u);
  EXPECT_EQ(connected.items, (std::vector<uint32_t>{0, 1, 2, 3}));
  // Light weights do not: 0.01 * 2 * 16 = 0.32 is far below 92 - 20.
  const Graph light({{{1, 0.01f, 0}}, {{0, 0.01f, 0}}, {{3, 0.01f, 0}}, {{2, 0.01f, 0}}});
  light.attach(input, true, false);
  EXPECT_EQ(cluster(input, makeConfig(2, 2)).items, (std::vector<uint32_t>{0, 2, 1, 3}));
}

TEST(Connectivity, SelfConnectionsAreIgnored)
{
  Items                                                          items = randomBoxes(50, 3, 1.0f);
  nvcluster_Input                                                input = items.input();
  const nvcluster::ClusterStorage                                plain = cluster(input, makeConfig(4, 8));
  std::vector<std::vector<std::tuple<uint32_t, float, uint8_t>>> edges(50);
  for(uint32_t i = 0; i < 50; ++i)
    edges[i].push_back({i, 100.0f, 0});
  const Graph self(edges);
  self.attach(input, true, false);
  const nvcluster::ClusterStorage withSelf = cluster(input, makeConfig(4, 8));
  EXPECT_EQ(plain.items, withSelf.items);
}

TEST(VertexLimit, RowOfQuadsMakesRunsOfFour)
{
  // 16 unit quads in a row along x; quad i has vertices 2i .. 2i+3 and shares
  // its local vertices 2, 3 with quad i+1 (bits 0b1100) and 0, 1 with quad
  // i-1 (bits 0b0011). A run of m quads has 2m + 2 vertices, so a limit of 10
  // allows 4. The SAH halves the row: 16 -> 8 + 8 -> four runs of 4.
  Items                                                          items;
  std::vector<std::vector<std::tuple<uint32_t, float, uint8_t>>> edges(16);
  for(uint32_t i = 0; i < 16; ++i)
  {
    items.add(box({float(i), 0, 0}, {float(i + 1), 1, 0}));
    if(i > 0)
      edges[i].push_back({i - 1, 1.0f, 0b0011});
    if(i < 15)
      edges[i].push_back({i + 1, 1.0f, 0b1100});
  }
  const Graph     graph(edges);
  nvcluster_Input input = items.input();
  graph.attach(input, false, true);
  nvcluster_Config config                = limitConfig(100, 10);
  config.itemVertexCount                 = 4;
  const nvcluster::ClusterStorage result = cluster(input, config);
  ASSERT_EQ(result.clusterItemRanges.size(), 4u);
  for(const nvcluster_Range& r : result.clusterItemRanges)
    EXPECT_EQ(r.count, 4u);
  // A limit of 8 allows runs of 3: 16 = 3 + 3 + ... needs at least 6 clusters.
  config.maxClusterVertices               = 8;
  const nvcluster::ClusterStorage tighter = cluster(input, config);
  EXPECT_GE(tighter.clusterItemRanges.size(), 6u);
  for(const nvcluster_Range& r : tighter.clusterItemRanges)
    EXPECT_LE(r.count, 3u);
}

TEST(VertexLimit, ItemVerticesOfAQuadGrid)
{
  // A 3x3 grid of quads over a 4x4 vertex grid; quad (x, y) uses vertices
  // v = y*4 + x, v+1, v+5, v+4 (local 0..3). The centre quad (4) touches all
  // eight others: edge neighbours 1, 3, 5, 7 share two vertices, corner
  // neighbours 0, 2, 6, 8 one.
  std::vector<uint32_t> vertices;
  for(uint32_t y = 0; y < 3; ++y)
    for(uint32_t x = 0; x < 3; ++x)
    {
      const uint32_t v = y * 4 + x;
      vertices.insert(vertices.end(), {v, v + 1, v + 5, v + 4});
    }
  const nvcluster::MeshConnections c      = nvcluster::makeMeshConnections(false, vertices, 9, 4, 16);
  const nvcluster_Range            centre = c.ranges[4];
  ASSERT_EQ(centre.count, 8u);
  std::vector<uint32_t> neighbours(c.targets.begin() + centre.offset, c.targets.begin() + centre.offset + centre.count);
  EXPECT_EQ(neighbours, (std::vector<uint32_t>{0, 1, 2, 3, 5, 6, 7, 8}));
  for(uint32_t k = 0; k < 8; ++k)
  {
    const uint32_t target = neighbours[k];
    const int      shared = std::popcount(unsigned(c.vertexBits[centre.offset + k]));
    EXPECT_EQ(shared, target % 2 == 1 ? 2 : 1) << "neighbour " << target;
  }
  // Quad 4 with quad 5 (to its right): the centre's local 1 and 2 (v+1, v+5).
  EXPECT_EQ(c.vertexBits[centre.offset + 4], 0b0110);
  // The corner quad 0 has neighbours 1, 3, 4 only.
  EXPECT_EQ(c.ranges[0].count, 3u);
  for(uint32_t i = 0; i < 9; ++i)
    for(uint32_t k = c.ranges[i].offset; k < c.ranges[i].offset + c.ranges[i].count; ++k)
      EXPECT_NE(c.targets[k], i);

  // Through the API: 9 quads, 16 vertices; a limit of 9 fits four quads in a
  // 2x2 block (9 vertices) and never more vertices than that.
  Items items;
  for(uint32_t y = 0; y < 3; ++y)
    for(uint32_t x = 0; x < 3; ++x)
      items.add(box({float(x), float(y), 0}, {float(x + 1), float(y + 1), 0}));
  nvcluster_Input input                  = items.input();
  input.itemVertices                     = vertices.data();
  input.vertexCount                      = 16;
  nvcluster_Config config                = limitConfig(9, 9);
  config.itemVertexCount                 = 4;
  const nvcluster::ClusterStorage result = cluster(input, config);
  for(uint32_t count : clusterVertexCounts(result, vertices, 4))
    EXPECT_LE(count, 9u);
}

TEST(VertexLimit, DisconnectedQuadsOnePerCluster)
{
  // Quads with no shared vertices and a limit of 4 vertices: one quad each.
  Items                 items;
  std::vector<uint32_t> vertices;
  for(uint32_t i = 0; i < 12; ++i)
  {
    items.add(box({float(i) * 2, 0, 0}, {float(i) * 2 + 1, 1, 0}));
    vertices.insert(vertices.end(), {4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3});
  }
  nvcluster_Input input                  = items.input();
  input.itemVertices                     = vertices.data();
  input.vertexCount                      = 48;
  nvcluster_Config config                = limitConfig(8, 4);
  config.itemVertexCount                 = 4;
  const nvcluster::ClusterStorage result = cluster(input, config);
  ASSERT_EQ(result.clusterItemRanges.size(), 12u);
  // A limit of 8 allows two disconnected quads per cluster, but bisection is
  // greedy: the SAH halves the row 12 -> 6 + 6 -> four runs of 3 (12 vertices,
  // over the limit), and each run of 3 splits into 1 + 2: 8 clusters.
  config.maxClusterVertices             = 8;
  const nvcluster::ClusterStorage pairs = cluster(input, config);
  for(uint32_t count : clusterVertexCounts(pairs, vertices, 4))
    EXPECT_LE(count, 8u);
  EXPECT_EQ(pairs.clusterItemRanges.size(), 8u);
}

TEST(VertexLimit, ZeroMeansNoLimit)
{
  const Mesh                   mesh = gridMesh(20, 20);
  const MeshInput              meshInput(mesh);
  const std::vector<uint32_t>& vertices = meshInput.vertices;
  const nvcluster_Input        input    = meshInput.input;
  nvcluster_Config             noLimit  = makeConfig(32, 128);
  nvcluster_Config             zero     = noLimit;
  zero.maxClusterVertices               = 0;
  const nvcluster::ClusterStorage a = cluster(input, noLimit), b = cluster(input, zero);
  EXPECT_EQ(a.items, b.items);
  EXPECT_EQ(a.clusterItemRanges.size(), b.clusterItemRanges.size());
  // And with both, clusters can hold more than 64 vertices: the limit is off.
  const std::vector<uint32_t> counts = clusterVertexCounts(a, vertices, 3);
  EXPECT_GT(*std::max_element(counts.begin(), counts.end()), 64u);
}

TEST(VertexLimit, PropertiesOnGeneratedMeshes)
{
  expectVertexLimitsHold(gridMesh(60, 55), "grid");
  expectVertexLimitsHold(icosphere(4), "icosphere");
}

TEST(VertexLimit, Deterministic)
{
  const Mesh            mesh = gridMesh(220, 210);
  const MeshInput       meshInput(mesh);
  const nvcluster_Input input = meshInput.input;
  for(const nvcluster_Config& config : {limitConfig(128, 128), limitConfig(64, 64, 0.5f)})
  {
    const nvcluster::ClusterStorage sequential = cluster(input, config, false);
    for(int threads : {1, 2, 4})
    {
      tbb::global_control             limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
      const nvcluster::ClusterStorage parallel = cluster(input, config, true);
      EXPECT_EQ(sequential.items, parallel.items) << threads << " threads";
      ASSERT_EQ(sequential.clusterItemRanges.size(), parallel.clusterItemRanges.size());
      EXPECT_EQ(0, std::memcmp(sequential.clusterItemRanges.data(), parallel.clusterItemRanges.data(),
                               parallel.clusterItemRanges.size() * sizeof(nvcluster_Range)));
    }
  }
}

TEST(VertexLimit, UnderfillVerticesFillsClustersBetter)
{
  // A triangle grid at [1, 128] with a 64-vertex limit: with
  // costUnderfillVertices = 1 the splits favour full vertex counts, so the
  // mean unique-vertex fill rises and the cluster count does not.
  const Mesh                   mesh = gridMesh(64, 64);
  const MeshInput              meshInput(mesh);
  const std::vector<uint32_t>& vertices = meshInput.vertices;
  const nvcluster_Input        input    = meshInput.input;
  auto                         stats    = [&](float costUnderfillVertices) {
    const nvcluster::ClusterStorage result = cluster(input, limitConfig(128, 64, costUnderfillVertices));
    const std::vector<uint32_t>     counts = clusterVertexCounts(result, vertices, 3);
    double                          fill   = 0;
    for(uint32_t c : counts)
      fill += double(c) / 64.0;
    return std::pair<size_t, double>(result.clusterItemRanges.size(), fill / double(counts.size()));
  };
  const auto [clustersOff, fillOff] = stats(0.0f);
  const auto [clustersOn, fillOn]   = stats(1.0f);
  EXPECT_GT(fillOn, fillOff);
  EXPECT_LE(clustersOn, clustersOff);
}

TEST(Connectivity, TriangleConnectionsHelper)
{
  // Two triangles sharing an edge (1, 2), and a third touching vertex 2 only.
  const std::vector<uint32_t>      indices{0, 1, 2, 2, 1, 3, 2, 4, 5};
  const nvcluster::ItemConnections edges =
      nvcluster::makeTriangleConnections(indices.data(), 3, nvcluster::TriangleAdjacency::SharedEdges);
  ASSERT_EQ(edges.connectionTargetItems, (std::vector<uint32_t>{1, 0}));
  EXPECT_EQ(edges.connectionWeights, (std::vector<float>{2.0f, 2.0f}));
  EXPECT_EQ(edges.connectionVertexBits[0], 0b110);  // triangle 0's corners 1 and 2
  EXPECT_EQ(edges.connectionVertexBits[1], 0b011);  // triangle 1's corners 0 and 1
  EXPECT_EQ(edges.itemConnectionRanges[2].count, 0u);
  const nvcluster::ItemConnections vertices =
      nvcluster::makeTriangleConnections(indices.data(), 3, nvcluster::TriangleAdjacency::SharedVertices);
  EXPECT_EQ(vertices.itemConnectionRanges[2].count, 2u);
  EXPECT_EQ(vertices.connectionTargetItems, (std::vector<uint32_t>{1, 2, 0, 2, 0, 1}));
  EXPECT_EQ(vertices.connectionWeights, (std::vector<float>{2, 1, 2, 1, 1, 1}));

  // Used for a build: shared-edge weights on a grid keep every property.
  const Mesh            mesh  = gridMesh(30, 30);
  const Items           items = mesh.items();
  std::vector<uint32_t> flat  = flatIndices(mesh);
  nvcluster_Input       input = items.input();
  nvcluster::makeTriangleConnections(flat.data(), uint32_t(mesh.triangles.size()),
                                     nvcluster::TriangleAdjacency::SharedEdges)
      .attach(input);
  // (attach() keeps pointers: hold the connections.)
  const nvcluster::ItemConnections held = nvcluster::makeTriangleConnections(
      flat.data(), uint32_t(mesh.triangles.size()), nvcluster::TriangleAdjacency::SharedEdges);
  held.attach(input);
  const nvcluster_Config          config = makeConfig(32, 128);
  const nvcluster::ClusterStorage result = cluster(input, config);
  expectValidClustering(items, config, result.clusterItemRanges, result.items);
  // User bits with a vertex limit work through the C API (difference 2 in
  // doc/algorithm.md, "The C boundary").
  const nvcluster::ClusterStorage limited = cluster(input, limitConfig(128, 64));
  for(uint32_t count : clusterVertexCounts(limited, flat, 3))
    EXPECT_LE(count, 64u);
}

// A vertex limit on a triangle soup: connection ranges of zero connections and
// null vertex bits are valid (deliberate difference 2 of the API contract,
// doc/algorithm.md "The C boundary": only a limit with no way to count
// vertices is refused), as in nv_cluster_builder.
TEST(VertexLimit, NoConnectionsNeedNoBits)
{
  Items items;
  items.add(box({0, 0, 0}, {1, 1, 0}));
  items.add(box({5, 0, 0}, {6, 1, 0}));
  std::vector<nvcluster_Range> ranges(2, nvcluster_Range{0, 0});
  nvcluster_Input              input = items.input();
  input.itemConnectionRanges         = ranges.data();
  input.connectionCount              = 0;
  ASSERT_EQ(input.connectionTargetItems, nullptr);
  ASSERT_EQ(input.connectionVertexBits, nullptr);
  const nvcluster_Config       config = limitConfig(8, 4);  // 3 vertices per item: one triangle each
  ScopedContext                context;
  std::vector<nvcluster_Range> clusterRanges(2);
  std::vector<uint32_t>        clusterItems(2);
  nvcluster_OutputClusters     output{clusterRanges.data(), clusterItems.data(), 2, 2};
  ASSERT_EQ(nvclusterBuild(context.context, &config, &input, &output), NVCLUSTER_SUCCESS);
  EXPECT_EQ(output.clusterCount, 2u);
  EXPECT_EQ(clusterRanges[0].count, 1u);
  EXPECT_EQ(clusterRanges[1].count, 1u);
  // Connections without bits, or no connection ranges at all, still cannot count vertices.
  std::vector<uint32_t> targets{1, 0};
  ranges                      = {{0, 1}, {1, 1}};
  std::vector<float> weights  = {1.0f, 1.0f};
  input.connectionTargetItems = targets.data();
  input.connectionWeights     = weights.data();
  input.connectionCount       = 2;
  EXPECT_EQ(nvclusterBuild(context.context, &config, &input, &output),
            NVCLUSTER_ERROR_MAX_CLUSTER_VERTICES_WITHOUT_CONNECTION_BITS);
  input = items.input();
  EXPECT_EQ(nvclusterBuild(context.context, &config, &input, &output),
            NVCLUSTER_ERROR_MAX_CLUSTER_VERTICES_WITHOUT_CONNECTION_BITS);
}

TEST(VertexLimit, TriangleSoupThroughItemConnections)
{
  // Two triangles that share no vertex: attach() gives empty ranges and the
  // null data() of the empty connection arrays.
  const std::vector<uint32_t> indices{0, 1, 2, 3, 4, 5};
  const Items                 items = [] {
    Items i;
    i.add(box({0, 0, 0}, {1, 1, 0}));
    i.add(box({5, 0, 0}, {6, 1, 0}));
    return i;
  }();
  for(nvcluster::TriangleAdjacency adjacency :
      {nvcluster::TriangleAdjacency::SharedEdges, nvcluster::TriangleAdjacency::SharedVertices})
  {
    const nvcluster::ItemConnections connections = nvcluster::makeTriangleConnections(indices.data(), 2, adjacency);
    nvcluster_Input                  input       = items.input();
    connections.attach(input);
    EXPECT_EQ(input.connectionCount, 0u);
    EXPECT_EQ(input.connectionVertexBits, nullptr);
    const nvcluster::ClusterStorage result = cluster(input, limitConfig(8, 4));
    EXPECT_EQ(result.clusterItemRanges.size(), 2u);
  }
}
