#include "cluster/cluster_table.hpp"

#include "base/float_text.hpp"
#include "cluster/cluster_stats.hpp"

#include <cinttypes>
#include <cstdio>

namespace clusterlab {

std::string clusterTableCsv(const ClusterTable& table)
{
  std::string             csv = "cluster,triangles,vertices,min_x,min_y,min_z,max_x,max_y,max_z,surface_area,"
                                "primary_pierced,ao_pierced,primary_visits,ao_visits\n";
  char                    line[160];
  const ClusterRayCounts& rays = table.rays;
  for(size_t c = 0; c < table.triangles.size(); ++c)
  {
    std::snprintf(line, sizeof(line), "%zu,%u,%u", c, table.triangles[c], table.vertices[c]);
    csv += line;
    const nvcluster_AABB& box = table.boxes[c];
    for(const float* corner : {box.bboxMin, box.bboxMax})
      for(int k = 0; k < 3; ++k)
      {
        csv += ',';
        csv += shortestFloatText(double(corner[k]));
      }
    std::snprintf(line, sizeof(line), ",%.9g,%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%" PRIu64 "\n", 2.0 * boxHalfArea(box),
                  rays.primaryPierced[c], rays.aoPierced[c], rays.primaryVisits[c], rays.aoVisits[c]);
    csv += line;
  }
  return csv;
}

}  // namespace clusterlab
