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

// The method's figures beside its pictures: the modelled cost (lower is
// cheaper) and the measured throughput (higher is faster), both two-level
// over flat, so that a reader sees at once whether they agree.
std::string caption(const MethodResult& m, const FlatFigures& flat)
{
  const ClusterFigures& c = *m.clusters;
  char                  text[384];
  std::snprintf(text, sizeof(text),
                "%s\n%u clusters, fill %.2f\nSA ratio %.2f\nover every view:\nvisits/primary %.2f\npierced/primary "
                "%.2f\nvisits/AO %.2f\npierced/AO %.2f\ntwo-level/flat,\nprimary / AO:\nmodelled cost %.2f / %.2f\n"
                "throughput %.2f / %.2f",
                m.method.c_str(), c.metrics.basic.clusterCount, c.metrics.basic.fill, c.metrics.basic.saRatio,
                c.visitsPerPrimaryRay, c.piercedPerPrimaryRay, c.visitsPerAoRay, c.piercedPerAoRay,
                costRatio(c.primaryCost, flat.primaryCost, kPrimaryCostWeights),
                costRatio(c.aoCost, flat.aoCost, kAoCostWeights), m.primaryRatio(), m.aoRatio());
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

namespace {

// The scales of one view's sheet: primary counts (visits and pierced on one
// scale, so that the two kinds of count compare by colour), AO counts, times.
struct ViewScales
{
  HeatScale primary, ao, time;
};
ViewScales viewScales(const TracedView& flatView, const std::vector<MethodResult>& methods, size_t v)
{
  std::vector<NamedMap> primaryMaps, aoMaps, timeMaps{{"flat", &flatView.cycles}};
  for(const MethodResult& m : methods)
    if(m.pictures && v < m.pictures->views.size())
    {
      const ViewPictures& p = m.pictures->views[v];
      primaryMaps.push_back({m.method, &p.visits});
      aoMaps.push_back({m.method, &p.aoVisits});
      timeMaps.push_back({m.method, &p.cycles});
    }
  const SharedScale primary = sharedScale(primaryMaps), ao = sharedScale(aoMaps), time = sharedScale(timeMaps);
  return {{primary.max, "boxes per ray", primary.note},
          {ao.max, "boxes per AO ray", ao.note},
          {time.max, "cycles", time.note}};
}

std::string sheetName(size_t v)
{
  return v == 0 ? "comparison.png" : "comparison-view" + std::to_string(v + 1) + ".png";
}

}  // namespace

PictureFiles writePictures(const std::string& folder, const FlatReference& flat,
                           const std::vector<MethodResult>& methods, const TraceSettings& trace)
{
  const fs::path    out = folder;
  const uint32_t    w = trace.width, h = trace.height;
  const size_t      pixels  = size_t(w) * h;
  const bool        withAo  = trace.aoSamples > 0;
  const std::string noAo    = "n/a: no AO rays (--ao-samples 0)";
  const std::string noBoxes = "n/a: flat has no cluster boxes";
  PictureFiles      files;
  files.ao = "ao.png";
  for(size_t v = 0; v < flat.views.size(); ++v)
  {
    const TracedView& flatView = flat.views[v];
    std::vector<bool> hit(pixels);
    for(size_t p = 0; p < pixels; ++p)
      hit[p] = flatView.primary.hits[p].triangle != kNoHit;
    const Image      ao     = aoPicture(aoOrOpen(flatView.ao, pixels), hit, w, h);
    const ViewScales scales = viewScales(flatView, methods, v);
    const Image      flatTime =
        heatmapImage(flatView.cycles, w, h, scales.time, "trace time per pixel (primary and AO rays), flat");
    std::vector<SheetRow> rows;
    rows.push_back({"flat\n(no clusters)",
                    {ao, blankCell(w, h, noBoxes), blankCell(w, h, noBoxes), blankCell(w, h, withAo ? noBoxes : noAo),
                     blankCell(w, h, withAo ? noBoxes : noAo), flatTime}});
    if(v == 0)
    {
      writePng((out / files.ao).string(), ao);
      writePng((out / "flat_time.png").string(), flatTime);
      writeExr((out / "flat_time.exr").string(), flatView.cycles, w, h);
    }
    for(const MethodResult& m : methods)
    {
      if(!m.pictures || v >= m.pictures->views.size())
        continue;
      const ViewPictures& p = m.pictures->views[v];
      const Image         clusters =
          titledImage(clusterImage(p.clusterOfPixel, aoOrOpen(p.ao, pixels), w, h), "clusters, one colour each");
      const Image visits  = heatmapImage(p.visits, w, h, scales.primary, "cluster visits per primary ray (Embree)");
      const Image pierced = heatmapImage(p.pierced, w, h, scales.primary, "cluster boxes pierced per primary ray");
      const Image aoVisits =
          withAo ? heatmapImage(p.aoVisits, w, h, scales.ao, "cluster visits per AO ray, pixel mean (Embree)")
                 : blankCell(w, h, noAo);
      const Image aoPierced =
          withAo ? heatmapImage(p.aoPierced, w, h, scales.ao, "cluster boxes pierced per AO ray, pixel mean")
                 : blankCell(w, h, noAo);
      const Image cycles =
          heatmapImage(p.cycles, w, h, scales.time, "trace time per pixel (primary and AO rays), two-level");
      if(v == 0)
      {
        const MethodPictureFiles names{m.method,
                                       m.method + "_clusters.png",
                                       m.method + "_visits.png",
                                       m.method + "_pierced.png",
                                       m.method + "_time.png",
                                       m.method + "_visits.exr",
                                       m.method + "_pierced.exr",
                                       m.method + "_time.exr"};
        writePng((out / names.clusters).string(), clusters);
        writePng((out / names.visits).string(), visits);
        writePng((out / names.time).string(), cycles);
        writePng((out / names.pierced).string(), pierced);
        writeExr((out / names.visitsExr).string(), p.visits, w, h);
        writeExr((out / names.piercedExr).string(), p.pierced, w, h);
        writeExr((out / names.timeExr).string(), p.cycles, w, h);
        files.methods.push_back(names);
      }
      rows.push_back({caption(m, flat.figures), {clusters, visits, pierced, aoVisits, aoPierced, cycles}});
    }
    const std::string viewTitle = "view " + std::to_string(v + 1) + " of " + std::to_string(flat.views.size());
    files.comparisons.push_back(sheetName(v));
    writePng((out / files.comparisons.back()).string(),
             comparisonSheet(rows, {viewTitle + ": clusters", "visits / primary ray (Embree)",
                                    "pierced / primary ray (exact)", "visits / AO ray (Embree)",
                                    "pierced / AO ray (exact)", "trace time"}));
  }
  return files;
}

}  // namespace clusterlab
