// The library against a naive implementation of the reference algorithm
// (doc/algorithm.md, "Splitting a node"), written for clarity from the pure cost
// model: full sorts, every position of every axis evaluated with splitCost(),
// std::stable_partition, and, with connection weights, every node's cut
// recounted from its connections. The library's SIMD sweep, its pruning of
// positions that cannot win, its chunking, its parallel scheduling and the
// connection deltas it hands from a node to its children must all give
// exactly the same clusters.
#include "../src/bisection.hpp"
#include "../src/cost_model.hpp"
#include "../src/split_sweep.hpp"
#include "test_util.hpp"

#include <nvcluster/nvcluster_connections.hpp>

#include <algorithm>
#include <array>
#include <random>

using namespace test;

namespace {

struct NaiveClusterer
{
  const Items&                         items;
  nvcluster_Config                     config;
  std::array<std::vector<uint32_t>, 3> lists;
  std::vector<nvcluster_Range>         clusters;
  // Optional, with integer weights: then every sum of them is exact, in
  // float as here in int64, whatever its order.
  const nvcluster::ItemConnections* connections = nullptr;

  // cut[i] for the node's list along one axis: for every item before i, the
  // weight of its connections to node items after it minus those to items
  // before it (the ratio cut's definition, doc/algorithm.md).
  std::vector<float> cuts(const uint32_t* list, uint32_t n) const
  {
    std::vector<int64_t> position(items.size(), -1);
    for(uint32_t k = 0; k < n; ++k)
      position[list[k]] = k;
    std::vector<float> cut(n, 0.0f);
    int64_t            sum = 0;
    for(uint32_t k = 0; k < n; ++k)
    {
      cut[k]                  = float(sum);
      const nvcluster_Range r = connections->itemConnectionRanges[list[k]];
      for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
      {
        const int64_t p = position[connections->connectionTargetItems[c]];
        const auto    w = int64_t(connections->connectionWeights[c]);
        if(p >= 0 && p != int64_t(k))
          sum += p > int64_t(k) ? w : -w;
      }
    }
    return cut;
  }

  nvcluster::Aabb box(uint32_t item) const
  {
    const nvcluster_AABB& b = items.boxes[item];
    return {{b.bboxMin[0], b.bboxMin[1], b.bboxMin[2]}, {b.bboxMax[0], b.bboxMax[1], b.bboxMax[2]}};
  }

  void run()
  {
    const uint32_t n = items.size();
    for(uint32_t axis = 0; axis < 3; ++axis)
    {
      lists[axis].resize(n);
      for(uint32_t i = 0; i < n; ++i)
        lists[axis][i] = i;
      auto key = [&](uint32_t item) {
        const nvcluster_Vec3f& c = items.centroids[item];
        const float            v[3]{c.x + 0.0f, c.y + 0.0f, c.z + 0.0f};
        return std::array<float, 3>{v[axis], v[(axis + 1) % 3], v[(axis + 2) % 3]};
      };
      std::sort(lists[axis].begin(), lists[axis].end(), [&](uint32_t a, uint32_t b) {
        const auto ka = key(a), kb = key(b);
        return ka != kb ? ka < kb : a < b;
      });
    }
    if(n > 0)
      split(0, n);
    std::sort(clusters.begin(), clusters.end(),
              [](nvcluster_Range a, nvcluster_Range b) { return a.offset < b.offset; });
  }

  void split(uint32_t begin, uint32_t n)
  {
    if(n <= config.maxClusterSize)
    {
      clusters.push_back({begin, n});
      return;
    }
    const uint32_t minSize = config.minClusterSize, maxSize = config.maxClusterSize;
    float          bestCost = std::numeric_limits<float>::max();
    uint32_t       bestAxis = ~0u, bestPosition = ~0u;
    for(bool relaxed : {false, true})
    {
      for(uint32_t axis = 0; axis < 3 && true; ++axis)
      {
        const uint32_t*              list = lists[axis].data() + begin;
        std::vector<nvcluster::Aabb> right(n + 1, nvcluster::kEmptyAabb);
        for(uint32_t k = n; k-- > 0;)
          right[k] = nvcluster::unite(right[k + 1], box(list[k]));
        const float              nodeHalfArea = nvcluster::halfArea(right[0]);
        nvcluster::Aabb          left         = nvcluster::kEmptyAabb;
        const std::vector<float> cut          = connections ? cuts(list, n) : std::vector<float>{};
        for(uint32_t i = 1; i < n; ++i)
        {
          left = nvcluster::unite(left, box(list[i - 1]));
          if(!nvcluster::isAdmissibleSplit(i, n, minSize, maxSize, relaxed))
            continue;
          const uint32_t underfill = nvcluster::underfillItems(i, maxSize) + nvcluster::underfillItems(n - i, maxSize);
          float cost = nvcluster::splitCost(i, n, left, right[i], nodeHalfArea, underfill, config.costUnderfill,
                                            config.costOverlap);
          if(connections)
            cost += nvcluster::ratioCutCost(cut[i], i, n);
          if(cost < bestCost)
          {
            bestCost     = cost;
            bestAxis     = axis;
            bestPosition = i;
          }
        }
      }
      if(bestAxis != ~0u)
        break;
    }
    ASSERT_NE(bestAxis, ~0u);
    std::vector<uint8_t> isLeft(items.size(), 0);
    for(uint32_t k = 0; k < bestPosition; ++k)
      isLeft[lists[bestAxis][begin + k]] = 1;
    for(uint32_t axis = 0; axis < 3; ++axis)
      std::stable_partition(lists[axis].begin() + begin, lists[axis].begin() + begin + n,
                            [&](uint32_t item) { return isLeft[item] != 0; });
    split(begin, bestPosition);
    split(begin + bestPosition, n - bestPosition);
  }
};

void expectSameAsNaive(const Items& items, const nvcluster_Config& config,
                       const nvcluster::ItemConnections* connections = nullptr)
{
  NaiveClusterer naive{items, config, {}, {}, connections};
  naive.run();
  nvcluster_Input input = items.input();
  if(connections)
  {
    connections->attach(input);
    input.connectionVertexBits = nullptr;
  }
  for(bool parallel : {false, true})
  {
    const nvcluster::ClusterStorage result = cluster(input, config, parallel);
    EXPECT_EQ(result.items, naive.lists[0]) << (parallel ? "parallel" : "sequential");
    ASSERT_EQ(result.clusterItemRanges.size(), naive.clusters.size());
    for(size_t c = 0; c < naive.clusters.size(); ++c)
    {
      EXPECT_EQ(result.clusterItemRanges[c].offset, naive.clusters[c].offset);
      EXPECT_EQ(result.clusterItemRanges[c].count, naive.clusters[c].count);
    }
  }
}

}  // namespace

TEST(ReferenceModel, SmallInputsManyConfigs)
{
  for(uint32_t seed = 1; seed <= 6; ++seed)
    for(const nvcluster_Config& config :
        {makeConfig(1, 4), makeConfig(4, 4, 0, 0), makeConfig(3, 7, 0.3f, 0.7f), makeConfig(8, 8),
         makeConfig(1, 16, 1.0f, 1.0f), makeConfig(5, 6, 0.0f, 0.1f)})
    {
      SCOPED_TRACE("seed " + std::to_string(seed) + " [" + std::to_string(config.minClusterSize) + "," +
                   std::to_string(config.maxClusterSize) + "]");
      expectSameAsNaive(randomBoxes(97 + 31 * seed, seed, 4.0f), config);
      expectSameAsNaive(duplicateCentroids(61 * seed, 5, seed), config);
    }
}

TEST(ReferenceModel, NodesLargerThanOneSweepChunk)
{
  // 40K items: the top nodes are swept in several chunks, and in parallel.
  expectSameAsNaive(randomBoxes(40000, 31, 2.0f), makeConfig(32, 128));
  expectSameAsNaive(gridMesh(150, 140).items(), makeConfig(1, 64, 0.5f, 0.5f));
  expectSameAsNaive(duplicateCentroids(30000, 900, 32), makeConfig(100, 100, 0.0f, 0.0f));
}

TEST(ReferenceModel, PlannedSweepsKeepTheFirstOfEqualCosts)
{
  // Nodes of at least kPlanMinItems items are swept only where their plan
  // (sweep_plan.hpp) cannot rule positions out, seeded with the block
  // boundaries' exact costs. Identical boxes make every position of a node
  // cost the same up to the underfill, and a lattice of unit boxes makes many
  // equal costs on every axis: the first in axis then position order must
  // still win, wherever the seed was found.
  Items identical;
  for(uint32_t i = 0; i < 5000; ++i)
    identical.add(box({0, 0, 0}, {1, 1, 1}));
  Items lattice;
  for(uint32_t i = 0; i < 6000; ++i)
  {
    const float x = float(i % 20), y = float((i / 20) % 30), z = float(i / 600);
    lattice.add(box({x, y, z}, {x + 1, y + 1, z + 1}));
  }
  for(const nvcluster_Config& config : {makeConfig(32, 128), makeConfig(1, 64, 0.5f, 0.5f), makeConfig(64, 64, 0, 0)})
  {
    expectSameAsNaive(identical, config);
    expectSameAsNaive(lattice, config);
  }
}

TEST(ReferenceModel, PlannedSweepsAtHighOverlapCosts)
{
  // A high overlap cost makes the best cut of a large node peel a small piece
  // off one end; the plan then prunes the middle blocks with a lower bound of
  // their overlap term (sweep_plan.cpp), which must never drop the cheapest
  // position. Far from the origin the bound's rounding slack matters: the
  // same boxes shifted by 10^4 and 10^6 must give the unpruned model's result.
  Items          clustered;
  const uint32_t columns = 12;
  for(uint32_t i = 0; i < 12000; ++i)
  {
    // Thin rods in columns: the boxes of most cuts overlap.
    const float x = float(i % columns) * 3.0f, z = float(i / columns) * 0.05f;
    clustered.add(box({x, 0.0f, z}, {x + 0.5f, 8.0f + float(i % 7), z + 0.5f}));
  }
  for(const float shift : {0.0f, 1e4f, 1e6f})
  {
    Items shifted;
    for(nvcluster_AABB b : clustered.boxes)
    {
      for(int k = 0; k < 3; ++k)
        b.bboxMin[k] += shift, b.bboxMax[k] += shift;
      shifted.add(b);
    }
    SCOPED_TRACE("shift " + std::to_string(shift));
    for(const nvcluster_Config& config :
        {makeConfig(32, 128, 0.015f, 1.75f), makeConfig(32, 128, 0.0f, 1.0f), makeConfig(16, 64, 1.0f, 1.75f)})
      expectSameAsNaive(shifted, config);
  }
  expectSameAsNaive(randomBoxes(20000, 51, 2.0f), makeConfig(32, 128, 0.015f, 1.75f));
  expectSameAsNaive(gridMesh(120, 110).items(), makeConfig(32, 128, 0.0f, 1.75f));
}

TEST(ReferenceModel, NegativeCostWeightsDisablePruningOnly)
{
  // The C API refuses negative weights (NVCLUSTER_ERROR_INVALID_COST), but the
  // sweep's pruning must still not depend on their sign: built through the
  // library's own entry, they must not change which position is cheapest.
  for(const auto& [items, config] : {std::pair{randomBoxes(3000, 41, 2.0f), makeConfig(8, 32, -0.2f, 0.1f)},
                                     std::pair{randomBoxes(3000, 42, 2.0f), makeConfig(8, 32, 0.1f, -0.3f)}})
  {
    NaiveClusterer naive{items, config, {}, {}};
    naive.run();
    nvcluster::BisectionConfig bisection;
    bisection.minClusterSize = config.minClusterSize;
    bisection.maxClusterSize = config.maxClusterSize;
    bisection.costUnderfill  = config.costUnderfill;
    bisection.costOverlap    = config.costOverlap;
    const nvcluster_Range whole{0, uint32_t(items.boxes.size())};
    for(bool parallel : {false, true})
    {
      std::vector<uint32_t>  order(items.boxes.size());
      nvcluster::Clustering  clustering;
      const nvcluster_Result r = nvcluster::buildClusters(parallel, bisection, {items.boxes, items.centroids, {}},
                                                          {&whole, 1}, order, clustering);
      ASSERT_EQ(r, NVCLUSTER_SUCCESS);
      EXPECT_EQ(order, naive.lists[0]) << (parallel ? "parallel" : "sequential");
      ASSERT_EQ(clustering.clusterItemRanges.size(), naive.clusters.size());
      for(size_t c = 0; c < naive.clusters.size(); ++c)
      {
        EXPECT_EQ(clustering.clusterItemRanges[c].offset, naive.clusters[c].offset);
        EXPECT_EQ(clustering.clusterItemRanges[c].count, naive.clusters[c].count);
      }
    }
    ScopedContext                context;
    const nvcluster_Input        input = items.input();
    std::vector<nvcluster_Range> ranges(items.boxes.size());
    std::vector<uint32_t>        out(items.boxes.size());
    nvcluster_OutputClusters     output{ranges.data(), out.data(), uint32_t(ranges.size()), uint32_t(out.size())};
    EXPECT_EQ(nvclusterBuild(context.context, &config, &input, &output), NVCLUSTER_ERROR_INVALID_COST);
  }
}

TEST(ReferenceModel, SimdSweepEqualsScalarSweep)
{
  // The sweep kernel alone, both paths, on random chunks with random bounds.
  std::mt19937 engine(5);
  auto         rng = [&engine] { return uint32_t(engine()); };
  for(int trial = 0; trial < 200; ++trial)
  {
    const uint32_t        n     = 2 + rng() % 300;
    Items                 items = randomBoxes(n, uint32_t(trial), 5.0f);
    std::vector<uint32_t> order(n);
    for(uint32_t i = 0; i < n; ++i)
      order[i] = i;
    std::shuffle(order.begin(), order.end(), engine);
    std::vector<int32_t> underfill(n);
    for(int32_t& u : underfill)
      u = (rng() % 5 == 0) ? nvcluster::kNotAdmissible : int32_t(rng() % 64);
    const uint32_t  begin  = rng() % 3 == 0 ? 0 : rng() % n;
    const uint32_t  size   = n - begin;
    nvcluster::Aabb before = nvcluster::kEmptyAabb;
    for(uint32_t k = 0; k < begin; ++k)
      before = nvcluster::unite(
          before,
          nvcluster::Aabb{
              {items.boxes[order[k]].bboxMin[0], items.boxes[order[k]].bboxMin[1], items.boxes[order[k]].bboxMin[2]},
              {items.boxes[order[k]].bboxMax[0], items.boxes[order[k]].bboxMax[1], items.boxes[order[k]].bboxMax[2]}});
    std::vector<float> extra(n);
    for(float& e : extra)
      e = float(rng() % 200) - 20.0f;  // connectivity costs, possibly slightly negative
    nvcluster::SweepInput        in{.boxes            = items.boxes.data(),
                                    .items            = order.data() + begin,
                                    .size             = size,
                                    .chunkBegin       = begin,
                                    .nodeCount        = n,
                                    .leftBefore       = before,
                                    .rightAfter       = nvcluster::kEmptyAabb,
                                    .nodeHalfArea     = float(rng() % 1000),
                                    .maxAbsCoordinate = 105.0f,
                                    .underfill        = underfill.data() + begin,
                                    .costUnderfill    = 0.1f * float(rng() % 4),
                                    .costOverlap      = 0.1f * float(rng() % 4),
                                    .extra            = trial % 3 == 0 ? extra.data() + begin : nullptr,
                                    .bound = trial % 2 ? std::numeric_limits<float>::max() : float(rng() % 5000)};
    nvcluster::SweepScratch      s1, s2;
    const nvcluster::SweepResult a = nvcluster::sweepChunk(in, s1);
    const nvcluster::SweepResult b = nvcluster::sweepChunkScalar(in, s2);
    ASSERT_EQ(a.position, b.position) << "trial " << trial;
    ASSERT_EQ(a.cost, b.cost) << "trial " << trial;
    for(int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(a.left.lo[k], b.left.lo[k]);
      ASSERT_EQ(a.right.hi[k], b.right.hi[k]);
    }
  }
}

// Integer weights: the library keeps each item's deltas and takes a split's
// crossing connections out of them instead of recounting every node, which
// must give the clusters of a recount. Meshes whose nodes are large enough to
// be split in parallel, a random graph with one-way, repeated and self
// connections, and weights too heavy to keep.
TEST(ReferenceModel, RatioCutOfIntegerWeights)
{
  const Mesh grid   = gridMesh(190, 180);  // 68,400 triangles
  const Mesh sphere = icosphere(4);        // 5,120
  for(const Mesh* mesh : {&grid, &sphere})
  {
    const std::vector<uint32_t> indices = flatIndices(*mesh);
    const uint32_t              count   = uint32_t(mesh->triangles.size());
    for(const nvcluster::TriangleAdjacency adjacency :
        {nvcluster::TriangleAdjacency::SharedEdges, nvcluster::TriangleAdjacency::SharedVertices})
    {
      const nvcluster::ItemConnections connections =
          nvcluster::makeTriangleConnections(indices.data(), count, adjacency);
      for(const nvcluster_Config& config : {makeConfig(32, 128), makeConfig(8, 32, 0.0f, 1.0f)})
      {
        SCOPED_TRACE(std::to_string(count) + " triangles, [" + std::to_string(config.minClusterSize) + "," +
                     std::to_string(config.maxClusterSize) + "], adjacency " + std::to_string(int(adjacency)));
        expectSameAsNaive(mesh->items(), config, &connections);
      }
    }
  }
  std::mt19937                       random(5);
  const Items                        items = randomBoxes(3000, 11, 2.0f);
  nvcluster::ItemConnections         graph;
  std::uniform_int_distribution<int> target(0, 2999), weight(0, 9), degree(0, 6);
  for(uint32_t item = 0; item < items.size(); ++item)
  {
    const uint32_t offset = uint32_t(graph.connectionTargetItems.size());
    const int      d      = degree(random);
    for(int c = 0; c < d; ++c)
    {
      graph.connectionTargetItems.push_back(c == 0 && item % 7 == 0 ? item : uint32_t(target(random)));
      graph.connectionWeights.push_back(float(weight(random)));
    }
    graph.itemConnectionRanges.push_back({offset, uint32_t(d)});
  }
  expectSameAsNaive(items, makeConfig(16, 64, 0.1f, 0.5f), &graph);

  // Weights scaled by 2^22: an item's sum is above 2^24, so every node
  // recounts its cut in float, which is exact here too (multiples of 2^22 far
  // below 2^46), and must match the naive model as well.
  const std::vector<uint32_t> indices = flatIndices(sphere);
  nvcluster::ItemConnections  heavy   = nvcluster::makeTriangleConnections(
         indices.data(), uint32_t(sphere.triangles.size()), nvcluster::TriangleAdjacency::SharedVertices);
  for(float& w : heavy.connectionWeights)
    w *= float(1u << 22);
  expectSameAsNaive(sphere.items(), makeConfig(8, 32), &heavy);
}

// A chain of items along x, each connected one way to the next item: along
// x every connection reaches forward and none backward, so a split that took
// one reach for the other, and so looked for crossing connections not far
// enough before its cut, would keep a crossing in a child's deltas, and the
// child's cut would differ from the naive recount. (Symmetric connections, as
// in the test above, reach as far both ways.)
TEST(ReferenceModel, RatioCutOfOneWayChain)
{
  std::mt19937                          random(17);
  std::uniform_real_distribution<float> jitter(0.0f, 0.2f), spread(0.0f, 40.0f);
  std::uniform_int_distribution<int>    weight(1, 4);
  constexpr uint32_t                    kCount = 6000;
  Items                                 items;
  nvcluster::ItemConnections            chain;
  for(uint32_t k = 0; k < kCount; ++k)
  {
    const float x = float(k) + jitter(random), y = spread(random), z = spread(random);
    items.add({{x - 0.3f, y - 0.3f, z - 0.3f}, {x + 0.3f, y + 0.3f, z + 0.3f}});
    const bool linked = k + 1 < kCount;
    chain.itemConnectionRanges.push_back({uint32_t(chain.connectionTargetItems.size()), linked ? 1u : 0u});
    if(linked)
    {
      chain.connectionTargetItems.push_back(k + 1);
      chain.connectionWeights.push_back(float(weight(random)));
    }
  }
  expectSameAsNaive(items, makeConfig(16, 64), &chain);
  expectSameAsNaive(items, makeConfig(8, 32, 0.0f, 1.0f), &chain);
}
