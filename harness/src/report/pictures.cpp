#include "report/pictures.hpp"

#include "report/images.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;

// Without AO rays every hit is open.
std::vector<float> aoOrOpen(const std::vector<float>& ao, size_t pixels)
{
  return ao.empty() ? std::vector<float>(pixels, 1.0f) : ao;
}

std::string caption(const MethodResult& m)
{
  const ClusterFigures& c = *m.clusters;
  char                  text[256];
  std::snprintf(
      text, sizeof(text),
      "%s\n%u clusters, fill %.2f\nSA ratio %.2f\nvisits/primary %.2f\npierced/primary %.2f\ntwo-level/flat %.2f",
      m.method.c_str(), c.metrics.basic.clusterCount, c.metrics.basic.fill, c.metrics.basic.saRatio,
      c.visitsPerPrimaryRay, c.piercedPerPrimaryRay, m.primaryRatio());
  return text;
}

}  // namespace

// Shared scales: the 99th percentile over all methods, so that a few
// outliers (interrupted pixels, grazing rays) do not flatten the maps.
float percentile99(std::vector<float> values)
{
  if(values.empty())
    return 1.0f;
  std::nth_element(values.begin(), values.begin() + ptrdiff_t(values.size() * 99 / 100), values.end());
  return std::max(1.0f, values[values.size() * 99 / 100]);
}

PictureFiles writePictures(const std::string& folder, const FlatReference& flat,
                           const std::vector<MethodResult>& methods, const TraceSettings& trace)
{
  const fs::path           out = folder;
  const uint32_t           w = trace.width, h = trace.height;
  const size_t             pixels = size_t(w) * h;
  const TracedView&        view0  = flat.views[0];
  const std::vector<float> flatAo = aoOrOpen(view0.ao, pixels);
  std::vector<bool>        hit(pixels);
  for(size_t p = 0; p < pixels; ++p)
    hit[p] = view0.primary.hits[p].triangle != kNoHit;
  PictureFiles files;
  files.ao = "ao.png";
  writePng((out / files.ao).string(), aoImage(flatAo, hit, w, h));

  std::vector<float> allVisits, allCycles(view0.cycles);
  for(const MethodResult& m : methods)
    if(m.pictures)
    {
      allVisits.insert(allVisits.end(), m.pictures->visits.begin(), m.pictures->visits.end());
      allCycles.insert(allCycles.end(), m.pictures->cycles.begin(), m.pictures->cycles.end());
    }
  const float maxVisits = percentile99(std::move(allVisits)), maxCycles = percentile99(std::move(allCycles));

  std::vector<SheetRow> rows;
  rows.push_back({"flat\n(no clusters)",
                  {aoImage(flatAo, hit, w, h), Image(w, h + std::max(28u, h / 12), 0.08f),
                   Image(w, h + std::max(28u, h / 12), 0.08f),
                   heatmapImage(view0.cycles, w, h, maxCycles, "trace time (cycles)")}});
  writePng((out / "flat_time.png").string(), rows.back().images[3]);
  writeExr((out / "flat_time.exr").string(), view0.cycles, w, h);
  for(const MethodResult& m : methods)
  {
    if(!m.pictures)
      continue;
    const MethodPictures&    p = *m.pictures;
    const MethodPictureFiles names{m.method,
                                   m.method + "_clusters.png",
                                   m.method + "_visits.png",
                                   m.method + "_pierced.png",
                                   m.method + "_time.png",
                                   m.method + "_visits.exr",
                                   m.method + "_pierced.exr",
                                   m.method + "_time.exr"};
    const Image              clusters = clusterImage(p.clusterOfPixel, aoOrOpen(p.ao, pixels), w, h);
    const Image              visits   = heatmapImage(p.visits, w, h, maxVisits, "cluster visits per primary ray");
    // On the visits' scale, so that the two kinds of count compare by colour.
    const Image pierced = heatmapImage(p.pierced, w, h, maxVisits, "cluster boxes pierced per primary ray");
    const Image cycles  = heatmapImage(p.cycles, w, h, maxCycles, "trace time (cycles)");
    writePng((out / names.clusters).string(), clusters);
    writePng((out / names.visits).string(), visits);
    writePng((out / names.time).string(), cycles);
    writePng((out / names.pierced).string(), pierced);
    writeExr((out / names.visitsExr).string(), p.visits, w, h);
    writeExr((out / names.piercedExr).string(), p.pierced, w, h);
    writeExr((out / names.timeExr).string(), p.cycles, w, h);
    files.methods.push_back(names);
    rows.push_back({caption(m), {clusters, visits, pierced, cycles}});
  }
  files.comparison = "comparison.png";
  writePng((out / files.comparison).string(),
           comparisonSheet(rows, {"clusters", "cluster visits (Embree)", "boxes pierced (exact)", "trace time"}));
  return files;
}

}  // namespace clusterlab
