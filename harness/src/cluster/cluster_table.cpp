#include "cluster/cluster_table.hpp"

#include "base/float_text.hpp"
#include "cluster/cluster_metrics.hpp"
#include "cluster/cluster_stats.hpp"

#include <cinttypes>
#include <cstdio>

namespace clusterlab {

std::vector<ClusterRow> clusterShapes(const TriangleMesh& mesh, const ClusterItems& items, const Clustering& clustering)
{
  const std::vector<nvcluster_AABB> boxes   = clusterBoxes(items, clustering);
  const std::vector<uint32_t>       indices = flattenIndices(mesh);
  std::vector<uint32_t>             scratch;
  std::vector<ClusterRow>           rows(clustering.ranges.size());
  for(size_t c = 0; c < rows.size(); ++c)
  {
    rows[c].triangles   = clustering.ranges[c].count;
    rows[c].vertices    = uniqueVertexCount(indices, clustering.ranges[c], clustering.items, scratch);
    rows[c].box         = boxes[c];
    rows[c].surfaceArea = 2.0 * boxHalfArea(boxes[c]);
  }
  return rows;
}

std::string clusterTableCsv(std::span<const ClusterRow> rows)
{
  std::string csv = "cluster,triangles,vertices,min_x,min_y,min_z,max_x,max_y,max_z,surface_area,"
                    "primary_pierced,ao_pierced,primary_visits,ao_visits\n";
  char        line[160];
  for(size_t c = 0; c < rows.size(); ++c)
  {
    const ClusterRow& r = rows[c];
    std::snprintf(line, sizeof(line), "%zu,%u,%u", c, r.triangles, r.vertices);
    csv += line;
    for(const float* corner : {r.box.bboxMin, r.box.bboxMax})
      for(int k = 0; k < 3; ++k)
      {
        csv += ',';
        csv += shortestFloatText(double(corner[k]));
      }
    std::snprintf(line, sizeof(line), ",%.9g,%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%" PRIu64 "\n", r.surfaceArea,
                  r.primaryPierced, r.aoPierced, r.primaryVisits, r.aoVisits);
    csv += line;
  }
  return csv;
}

}  // namespace clusterlab
