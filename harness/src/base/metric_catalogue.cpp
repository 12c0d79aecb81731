#include "base/metric_catalogue.hpp"

#include "base/checked_write.hpp"
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace clusterlab {

const std::vector<MetricInfo>& metricCatalogue()
{
  using B = Better;
  using M = Measured;
  // Geometry figures are exact functions of the clusters: 1e-6 only absorbs
  // printing and summation order. The pierced counts can move by ~4e-5
  // relative between ISAs on a rare pixel (doc/run.md, "Two kinds of cluster
  // visits"), and hit agreement by one pixel in the same case.
  static const std::vector<MetricInfo> catalogue{
      {"fill", "mean cluster fill", "fraction of max size", "fill", B::higher, M::exact, true, true, 1e-6,
       "mean triangles per cluster / maximum"},
      {"sa_ratio", "cluster box area over scene box area", "ratio", "box area / scene area", B::lower, M::exact, true,
       true, 1e-6, "cluster box areas / scene box area", true, true},
      {"overlap_ratio", "pairwise cluster box overlap over scene box area", "ratio", "overlap area / scene area",
       B::lower, M::exact, true, true, 1e-6, "pairwise box intersections / scene box area", true, true},
      {"sah_cost_ratio", "two-level over flat SAH cost", "ratio", "SAH cost two-level / flat", B::lower, M::exact, true,
       true, 1e-6, "two-level / flat SAH cost", true, true},
      {"pierced_per_primary_ray", "cluster boxes pierced per primary ray", "boxes per ray, exact",
       "boxes pierced / primary ray", B::lower, M::exact, true, true, 1e-4,
       "exact cluster boxes pierced per primary ray", true, true},
      {"pierced_per_ao_ray", "cluster boxes pierced per AO ray", "boxes per ray, exact", "boxes pierced / AO ray",
       B::lower, M::exact, true, true, 1e-4, "exact cluster boxes pierced per AO ray", true, true},
      {"cost_ratio_primary", "modelled traversal cost two-level over flat, primary rays", "ratio, exact",
       "cost 2L/flat, primary", B::lower, M::exact, true, true, 1e-4,
       "exact cost of both levels' reference BVHs / flat's (trace/cost_model.hpp)", true, true},
      {"cost_ratio_ao", "modelled traversal cost two-level over flat, AO rays", "ratio, exact", "cost 2L/flat, AO",
       B::lower, M::exact, true, true, 1e-4,
       "exact cost of both levels' reference BVHs / flat's (trace/cost_model.hpp)", true, true},
      {"two_level_top_nodes_per_primary_ray", "top-level boxes entered per primary ray", "nodes per ray, exact",
       "top nodes / primary ray", B::lower, M::exact, true, false, 0.0, "exact; cost_ratio_primary weighs it", true},
      {"two_level_top_nodes_per_ao_ray", "top-level boxes entered per AO ray", "nodes per ray, exact",
       "top nodes / AO ray", B::lower, M::exact, true, false, 0.0, "exact; cost_ratio_ao weighs it", true},
      {"two_level_instances_per_primary_ray", "clusters entered per primary ray", "instances per ray, exact",
       "instances / primary ray", B::lower, M::exact, true, false, 0.0, "exact; cost_ratio_primary weighs it", true},
      {"two_level_instances_per_ao_ray", "clusters entered per AO ray", "instances per ray, exact",
       "instances / AO ray", B::lower, M::exact, true, false, 0.0, "exact; cost_ratio_ao weighs it", true},
      {"two_level_nodes_per_primary_ray", "bottom-level nodes entered per primary ray", "nodes per ray, exact",
       "bottom nodes / primary ray", B::lower, M::exact, true, false, 0.0, "exact; cost_ratio_primary weighs it", true},
      {"two_level_nodes_per_ao_ray", "bottom-level nodes entered per AO ray", "nodes per ray, exact",
       "bottom nodes / AO ray", B::lower, M::exact, true, false, 0.0, "exact; cost_ratio_ao weighs it", true},
      {"two_level_triangles_per_primary_ray", "two-level triangles tested per primary ray", "triangles per ray, exact",
       "2L triangles / primary ray", B::lower, M::exact, true, false, 0.0, "exact; cost_ratio_primary weighs it", true},
      {"two_level_triangles_per_ao_ray", "two-level triangles tested per AO ray", "triangles per ray, exact",
       "2L triangles / AO ray", B::lower, M::exact, true, false, 0.0, "exact; cost_ratio_ao weighs it", true},
      {"hit_agreement", "primary hits agreeing with flat", "fraction", "hit agreement", B::higher, M::exact, true, true,
       5e-4, "fraction of pixels where two-level hits what flat hits"},
      {"cluster_count", "cluster count", "clusters", "clusters", B::neither, M::exact, true, false, 0.0,
       "more clusters is not by itself worse: fill and costs judge it", true, false},
      {"visits_per_primary_ray", "cluster visits per primary ray", "boxes entered by Embree per ray",
       "boxes entered / primary ray", B::lower, M::embree, true, false, 0.0, "Embree's visits: depend on the CPU's ISA",
       true, true},
      {"visits_per_ao_ray", "cluster visits per AO ray", "boxes entered by Embree per ray", "boxes entered / AO ray",
       B::lower, M::embree, true, false, 0.0, "Embree's visits: depend on the CPU's ISA", true, true},
      {"clustering_seconds", "clustering time", "s", "clustering s", B::lower, M::timing, true, false, 0.0, "timing"},
      {"primary_mrays_two_level", "two-level primary ray throughput", "M rays/s", "primary Mrays/s", B::higher,
       M::timing, true, false, 0.0, "timing"},
      {"ao_mrays_two_level", "two-level AO ray throughput", "M rays/s", "AO Mrays/s", B::higher, M::timing, true, false,
       0.0, "timing"},
      {"primary_ratio", "primary rays two-level over flat throughput", "ratio", "primary 2L/flat", B::higher, M::timing,
       true, false, 0.0, "timing: two-level / flat primary throughput"},
      {"ao_ratio", "AO rays two-level over flat throughput", "ratio", "AO 2L/flat", B::higher, M::timing, true, false,
       0.0, "timing: two-level / flat AO throughput"},
      {"mean_unique_vertices", "mean unique vertices per cluster", "vertices", "vertices / cluster", B::neither,
       M::exact},
      {"max_unique_vertices", "largest unique vertex count of a cluster", "vertices", "max vertices", B::neither,
       M::exact},
      {"primary_mrays_flat", "flat primary ray throughput", "M rays/s", "flat primary Mrays/s", B::higher, M::timing},
      {"ao_mrays_flat", "flat AO ray throughput", "M rays/s", "flat AO Mrays/s", B::higher, M::timing},
      {"flat_nodes_per_primary_ray", "flat reference BVH nodes entered per primary ray", "nodes per ray, exact",
       "flat nodes / primary ray", B::neither, M::exact},
      {"flat_triangles_per_primary_ray", "flat triangles tested per primary ray", "triangles per ray, exact",
       "flat triangles / primary ray", B::neither, M::exact},
      {"flat_nodes_per_ao_ray", "flat reference BVH nodes entered per AO ray", "nodes per ray, exact",
       "flat nodes / AO ray", B::neither, M::exact},
      {"flat_triangles_per_ao_ray", "flat triangles tested per AO ray", "triangles per ray, exact",
       "flat triangles / AO ray", B::neither, M::exact},
      {"hit_ties", "primary hits at equal distance", "rays", "ties", B::neither, M::embree},
      {"hit_edge_cracks", "primary rays one structure hits on a triangle's edge and the other passes", "rays",
       "edge cracks", B::neither, M::embree},
      {"mean_ao_flat", "mean ambient occlusion, flat", "fraction unoccluded", "AO flat", B::neither, M::embree},
      {"mean_ao_two_level", "mean ambient occlusion, two-level", "fraction unoccluded", "AO two-level", B::neither,
       M::embree},
      {"build.flat_seconds", "flat build time", "s", "flat build s", B::lower, M::timing},
      {"build.flat_bytes", "flat structure memory", "bytes", "flat bytes", B::lower, M::embree},
      {"build.bottom_seconds", "bottom-level build time", "s", "bottom build s", B::lower, M::timing},
      {"build.top_seconds", "top-level build time", "s", "top build s", B::lower, M::timing},
      {"build.two_level_seconds", "two-level build time", "s", "two-level build s", B::lower, M::timing},
      {"build.bottom_bytes", "bottom-level memory", "bytes", "bottom bytes", B::lower, M::embree},
      {"build.top_bytes", "top-level memory", "bytes", "top bytes", B::lower, M::embree},
      {"build.counting_top_seconds", "counting structure build time", "s", "counting build s", B::lower, M::timing},
  };
  return catalogue;
}

const MetricInfo* findMetric(const std::string& name)
{
  for(const MetricInfo& m : metricCatalogue())
    if(name == m.name)
      return &m;
  return nullptr;
}

const char* betterName(Better better)
{
  return better == Better::lower ? "lower" : better == Better::higher ? "higher" : "neither";
}

const char* measuredName(Measured measured)
{
  return measured == Measured::exact ? "exact" : measured == Measured::embree ? "embree" : "timing";
}

std::string metricCatalogueJson()
{
  nlohmann::json metrics = nlohmann::json::array();
  for(const MetricInfo& m : metricCatalogue())
    metrics.push_back({{"name", m.name},
                       {"label", m.label},
                       {"unit", m.unit},
                       {"brief", m.brief},
                       {"better", betterName(m.better)},
                       {"measured", measuredName(m.measured)},
                       {"compared", m.compared},
                       {"gated", m.gated},
                       {"tolerance", m.tolerance},
                       {"ranks", m.ranks},
                       {"objective", m.objective}});
  return nlohmann::json{{"schema_version", 1}, {"tool", "clusterlab"}, {"kind", "metrics"}, {"metrics", metrics}}.dump(
             1) +
         "\n";
}

std::string metricCatalogueTable()
{
  std::string table = "metric                       better   measured compare          sweep tune    label\n";
  for(const MetricInfo& m : metricCatalogue())
  {
    char compare[32] = "-";
    if(m.gated)
      std::snprintf(compare, sizeof(compare), "gated %g", m.tolerance);
    else if(m.compared)
      std::snprintf(compare, sizeof(compare), "reported");
    char line[256];
    std::snprintf(line, sizeof(line), "%-28s %-8s %-8s %-16s %-5s %-7s %s [%s]\n", m.name, betterName(m.better),
                  measuredName(m.measured), compare, m.ranks ? "ranks" : "-", m.objective ? "minimum" : "-", m.label,
                  m.unit);
    table += line;
  }
  return table;
}

void writeMetricCatalogue(const std::string& folder)
{
  const std::filesystem::path path = std::filesystem::path(folder) / "metrics.json";
  writeFileChecked(path, metricCatalogueJson());
}

}  // namespace clusterlab
