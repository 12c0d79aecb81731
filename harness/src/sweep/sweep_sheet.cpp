#include "sweep/sweep_sheet.hpp"

#include "base/float_text.hpp"
#include "report/images.hpp"
#include "report/pictures.hpp"
#include "sweep/sweep_summary.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace clusterlab {
namespace {

using nlohmann::json;

bool isCorner(const json& record, const std::vector<json>& records, const std::vector<std::string>& knobs)
{
  for(const std::string& knob : knobs)
  {
    json lo = record["config"][knob], hi = lo;
    for(const json& r : records)
      lo = std::min(lo, r["config"][knob]), hi = std::max(hi, r["config"][knob]);
    if(record["config"][knob] != lo && record["config"][knob] != hi)
      return false;
  }
  return true;
}

std::string label(const SheetPoint& point, const std::vector<std::string>& knobs, const std::string& metric)
{
  std::string text = point.corner ? (point.best ? "corner, best\n" : "corner\n") : "best\n";
  for(const std::string& knob : knobs)
    text += knob + " " + configValueText(point.record["config"][knob]) + "\n";
  char value[64];
  std::snprintf(value, sizeof(value), "%.3f", metricOf(point.record, metric));
  const MetricInfo* known = findSweepMetric(metric);
  return text + metric + " " + value + (known ? std::string("\n(") + known->brief + ")" : "");
}

std::string fileName(const json& record)
{
  std::string name = "sheet_" + record["scene"].get<std::string>() + "_" + record["method"].get<std::string>() + ".png";
  for(char& c : name)
    if(!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      c = '_';
  return name;
}

}  // namespace

std::vector<std::string> varyingKnobs(const std::vector<json>& records)
{
  std::vector<std::string> knobs;
  if(records.empty())
    return knobs;
  for(auto it = records[0]["config"].begin(); it != records[0]["config"].end(); ++it)
    for(const json& r : records)
      if(r["config"].value(it.key(), json()) != it.value())
      {
        knobs.push_back(it.key());
        break;
      }
  return knobs;
}

SheetSelection selectSheetRows(const std::vector<json>& records, const std::string& metric)
{
  SheetSelection                 selection;
  const std::vector<std::string> knobs = varyingKnobs(records);
  selection.best                       = records.size();
  double bestValue                     = 0.0;
  for(size_t k = 0; k < records.size(); ++k)
  {
    if(isCorner(records[k], records, knobs))
      selection.rows.push_back(k);
    const double value = metricOf(records[k], metric);
    if(std::isfinite(value) && (selection.best == records.size() || value < bestValue))
      selection.best = k, bestValue = value;
  }
  selection.corners = selection.rows.size();
  if(selection.best < records.size() &&
     std::find(selection.rows.begin(), selection.rows.end(), selection.best) == selection.rows.end())
    selection.rows.push_back(selection.best);
  return selection;
}

std::string writeSweepSheet(const std::string& folder, const std::vector<SheetPoint>& points,
                            const std::vector<std::string>& knobs, const std::string& metric,
                            const TraceSettings& trace)
{
  std::vector<float> allVisits;
  for(const SheetPoint& p : points)
    allVisits.insert(allVisits.end(), p.pictures.visits.begin(), p.pictures.visits.end());
  const HeatScale       scale{percentile99(std::move(allVisits)), "boxes per ray", "99th percentile of the sheet"};
  std::vector<SheetRow> rows;
  for(const SheetPoint& p : points)
  {
    const std::vector<float> ao =
        p.pictures.ao.empty() ? std::vector<float>(p.pictures.clusterOfPixel.size(), 1.0f) : p.pictures.ao;
    rows.push_back(
        {label(p, knobs, metric),
         {titledImage(clusterImage(p.pictures.clusterOfPixel, ao, trace.width, trace.height), "clusters"),
          heatmapImage(p.pictures.visits, trace.width, trace.height, scale, "cluster visits per primary ray")}});
  }
  const json&       first = points.front().record;
  const std::string title = first["scene"].get<std::string>() + ", " + first["method"].get<std::string>();
  const std::string name  = fileName(first);
  writePng((std::filesystem::path(folder) / name).string(), comparisonSheet(rows, {title, "visits, one scale"}));
  return name;
}

}  // namespace clusterlab
