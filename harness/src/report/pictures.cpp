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
  std::snprintf(text, sizeof(text),
                "%s\n%u clusters, fill %.2f\nSA ratio %.2f\nvisits/primary %.2f\npierced/primary "
                "%.2f\ntwo-level/flat\nthroughput %.2f",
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

SharedScale sharedScale(const std::vector<NamedMap>& maps)
{
  std::vector<float> own;
  for(const NamedMap& m : maps)
    own.push_back(percentile99(*m.values));
  const float        lowest = own.empty() ? 1.0f : *std::min_element(own.begin(), own.end());
  SharedScale        scale;
  std::vector<float> pooled;
  for(size_t k = 0; k < maps.size(); ++k)
    if(own[k] > kOffScaleFactor * lowest)
      scale.offScale.push_back(maps[k].name);
    else
      pooled.insert(pooled.end(), maps[k].values->begin(), maps[k].values->end());
  scale.max  = percentile99(std::move(pooled));
  scale.note = "99th percentile of all methods";
  for(size_t k = 0; k < scale.offScale.size(); ++k)
    scale.note += (k == 0 ? " but " : k + 1 == scale.offScale.size() ? " and " : ", ") + scale.offScale[k];
  return scale;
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
  files.ao       = "ao.png";
  const Image ao = aoPicture(flatAo, hit, w, h);
  writePng((out / files.ao).string(), ao);

  std::vector<NamedMap> visitMaps, timeMaps{{"flat", &view0.cycles}};
  for(const MethodResult& m : methods)
    if(m.pictures)
    {
      visitMaps.push_back({m.method, &m.pictures->visits});
      timeMaps.push_back({m.method, &m.pictures->cycles});
    }
  // One scale per kind across methods; pierced on the visits' scale, so
  // that the two kinds of count compare by colour.
  const SharedScale visits = sharedScale(visitMaps), times = sharedScale(timeMaps);
  const HeatScale   visitScale{visits.max, "boxes per ray", visits.note};
  const HeatScale   timeScale{times.max, "cycles", times.note};

  std::vector<SheetRow> rows;
  rows.push_back({"flat\n(no clusters)",
                  {ao, blankCell(w, h, "n/a: flat has no clusters"), blankCell(w, h, "n/a: flat has no clusters"),
                   heatmapImage(view0.cycles, w, h, timeScale, "trace time per pixel, flat")}});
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
    const Image              clusters =
        titledImage(clusterImage(p.clusterOfPixel, aoOrOpen(p.ao, pixels), w, h), "clusters, one colour each");
    const Image visits  = heatmapImage(p.visits, w, h, visitScale, "cluster visits per primary ray (Embree)");
    const Image pierced = heatmapImage(p.pierced, w, h, visitScale, "cluster boxes pierced per primary ray");
    const Image cycles  = heatmapImage(p.cycles, w, h, timeScale, "trace time per pixel, two-level");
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
