#include "connectivity.hpp"

#include "parallel.hpp"

#include <algorithm>

namespace nvcluster {
namespace {

constexpr size_t kItemsPerChunk = 16384;

}  // namespace

MeshConnections makeMeshConnections(bool parallel, std::span<const uint32_t> itemVertices, uint32_t itemCount,
                                    uint32_t itemVertexCount, uint32_t vertexCount)
{
  const size_t references = size_t(itemCount) * itemVertexCount;

  // Vertex ids, compacted when vertexCount is much larger than what the items
  // reference (so the tables below stay proportional to the input).
  std::vector<uint32_t> compactIds;
  uint32_t              idCount = vertexCount;
  if(uint64_t(vertexCount) > 4 * uint64_t(references) + 1024)
  {
    compactIds.assign(itemVertices.begin(), itemVertices.end());
    std::sort(compactIds.begin(), compactIds.end());
    compactIds.erase(std::unique(compactIds.begin(), compactIds.end()), compactIds.end());
    idCount = uint32_t(compactIds.size());
  }
  auto vertexId = [&](size_t reference) {
    const uint32_t v = itemVertices[reference];
    return compactIds.empty()
               ? v
               : uint32_t(std::lower_bound(compactIds.begin(), compactIds.end(), v) - compactIds.begin());
  };

  // Vertex -> items table (CSR), items ascending per vertex. Each item is
  // listed once per local vertex that uses the vertex.
  std::vector<uint32_t> vertexItemOffsets(size_t(idCount) + 1, 0);
  for(size_t r = 0; r < references; ++r)
    ++vertexItemOffsets[vertexId(r) + 1];
  for(size_t v = 0; v < idCount; ++v)
    vertexItemOffsets[v + 1] += vertexItemOffsets[v];
  std::vector<uint32_t> vertexItems(references);
  {
    std::vector<uint32_t> cursor(vertexItemOffsets.begin(), vertexItemOffsets.end() - 1);
    for(size_t r = 0; r < references; ++r)
      vertexItems[cursor[vertexId(r)]++] = uint32_t(r / itemVertexCount);
  }

  // Neighbours of one item: (target, bits) sorted by target, merged.
  auto neighbours = [&](uint32_t item, std::vector<std::pair<uint32_t, uint32_t>>& out) {
    out.clear();
    for(uint32_t j = 0; j < itemVertexCount; ++j)
    {
      const uint32_t v = vertexId(size_t(item) * itemVertexCount + j);
      for(uint32_t k = vertexItemOffsets[v]; k < vertexItemOffsets[v + 1]; ++k)
        if(vertexItems[k] != item)
          out.emplace_back(vertexItems[k], 1u << j);
    }
    std::sort(out.begin(), out.end());
    size_t unique = 0;
    for(size_t k = 0; k < out.size(); ++k)
    {
      if(unique > 0 && out[unique - 1].first == out[k].first)
        out[unique - 1].second |= out[k].second;
      else
        out[unique++] = out[k];
    }
    out.resize(unique);
  };

  // Two passes, counting then filling, so that chunks write disjoint ranges.
  MeshConnections result;
  result.ranges.resize(itemCount);
  forEachRange(parallel, itemCount, kItemsPerChunk, [&](ChunkRange chunk) {
    std::vector<std::pair<uint32_t, uint32_t>> scratch;
    for(uint32_t item = uint32_t(chunk.begin); item < chunk.end; ++item)
    {
      neighbours(item, scratch);
      result.ranges[item].count = uint32_t(scratch.size());
    }
  });
  uint64_t total = 0;
  for(nvcluster_Range& r : result.ranges)
  {
    r.offset = uint32_t(total);
    total += r.count;
  }
  result.targets.resize(total);
  result.vertexBits.resize(total);
  forEachRange(parallel, itemCount, kItemsPerChunk, [&](ChunkRange chunk) {
    std::vector<std::pair<uint32_t, uint32_t>> scratch;
    for(uint32_t item = uint32_t(chunk.begin); item < chunk.end; ++item)
    {
      neighbours(item, scratch);
      for(size_t k = 0; k < scratch.size(); ++k)
      {
        result.targets[result.ranges[item].offset + k]    = scratch[k].first;
        result.vertexBits[result.ranges[item].offset + k] = nvcluster_VertexBits(scratch[k].second);
      }
    }
  });
  return result;
}

}  // namespace nvcluster
