#include "report/run_report.hpp"

#include "base/checked_write.hpp"
#include "base/json_csv.hpp"
#include "report/model_check.hpp"
#include "trace/views.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <tuple>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json boundsJson(const Bounds& b)
{
  return {{"min", {b.lo[0], b.lo[1], b.lo[2]}}, {"max", {b.hi[0], b.hi[1], b.hi[2]}}};
}

json imagesJson(const PictureFiles& files)
{
  json images = json::object();
  if(files.ao.empty())
    return images;
  images["ao"]          = files.ao;
  images["comparison"]  = files.comparisons.empty() ? std::string() : files.comparisons.front();
  images["comparisons"] = files.comparisons;  // one sheet per view
  for(const MethodPictureFiles& m : files.methods)
    images[m.method] = {{"clusters", m.clusters}, {"visits", m.visits},        {"pierced", m.pierced},
                        {"time", m.time},         {"visits_exr", m.visitsExr}, {"pierced_exr", m.piercedExr},
                        {"time_exr", m.timeExr}};
  return images;
}

}  // namespace

json loadJson(const MachineLoad& load)
{
  const auto known = [](double v) { return v < 0.0 ? json(nullptr) : json(v); };
  json       j{{"load_average_1min", known(load.loadAverage1)}, {"cpu_pressure_some_avg10", known(load.cpuPressure10)}};
  if(load.otherBusyCpus >= 0.0)
    j["other_busy_cpus"] = load.otherBusyCpus;
  return j;
}

json spreadJson(const std::vector<double>& samples)
{
  const Spread s = spreadOf(samples);
  return {{"n", s.n},   {"median", s.median}, {"min", s.min},   {"max", s.max},
          {"q1", s.q1}, {"q3", s.q3},         {"iqr", s.iqr()}, {"samples", samples}};
}

namespace {

// Every timing estimator's ratio with its interval (base/timing_estimators.hpp),
// and the name of the one primary_ratio and ao_ratio report.
json estimatorsJson(const TimedSamples& t)
{
  json out{{"default", estimatorName(kDefaultTimingEstimator)}};
  for(const auto& [kind, flat, twoLevel] :
      {std::tuple{"primary", &t.primaryFlat, &t.primaryTwoLevel}, std::tuple{"ao", &t.aoFlat, &t.aoTwoLevel}})
  {
    if(flat->repeats() == 0 || flat->repeats() != twoLevel->repeats())
      continue;
    json estimates = json::object();
    for(TimingEstimator e : kTimingEstimators)
    {
      const RatioEstimate r       = estimateRatio(e, *flat, *twoLevel);
      estimates[estimatorName(e)] = {{"ratio", r.ratio}, {"low", r.low}, {"high", r.high}};
    }
    out[kind] = estimates;
  }
  return out;
}

}  // namespace

namespace {

// The figures only a clustering has; flat gives nulls for most and the
// reference's own values for the rest.
double perRayOf(uint64_t total, const TraversalCounts& of)
{
  return of.rays ? double(total) / double(of.rays) : 0.0;
}

void clusterFields(json& m, const MethodResult& r, const FlatFigures& flat)
{
  if(!r.clusters)
  {
    for(const char* k : {"cluster_count", "fill", "sa_ratio", "overlap_ratio", "visits_per_primary_ray",
                         "visits_per_ao_ray", "pierced_per_primary_ray", "pierced_per_ao_ray", "clustering_seconds"})
      m[k] = nullptr;
    m["sah_cost_ratio"]     = 1.0;
    m["primary_ratio"]      = 1.0;
    m["ao_ratio"]           = 1.0;
    m["hit_agreement"]      = 1.0;
    m["cost_ratio_primary"] = 1.0;
    m["cost_ratio_ao"]      = 1.0;
    for(const char* k :
        {"two_level_top_nodes_per_primary_ray", "two_level_instances_per_primary_ray",
         "two_level_nodes_per_primary_ray", "two_level_triangles_per_primary_ray", "two_level_top_nodes_per_ao_ray",
         "two_level_instances_per_ao_ray", "two_level_nodes_per_ao_ray", "two_level_triangles_per_ao_ray"})
      m[k] = nullptr;
    return;
  }
  const ClusterFigures& c      = *r.clusters;
  m["cluster_count"]           = c.metrics.basic.clusterCount;
  m["clustering_seconds"]      = c.clusteringSeconds;
  m["size_histogram"]          = c.metrics.sizeHistogram;
  m["fill"]                    = c.metrics.basic.fill;
  m["mean_unique_vertices"]    = c.metrics.meanUniqueVertices;
  m["max_unique_vertices"]     = c.metrics.maxUniqueVertices;
  m["sa_ratio"]                = c.metrics.basic.saRatio;
  m["overlap_ratio"]           = c.metrics.overlapRatio;
  m["sah_cost_ratio"]          = c.metrics.sahCostRatio;
  m["visits_per_primary_ray"]  = c.visitsPerPrimaryRay;
  m["visits_per_ao_ray"]       = c.visitsPerAoRay;
  m["pierced_per_primary_ray"] = c.piercedPerPrimaryRay;
  m["pierced_per_ao_ray"]      = c.piercedPerAoRay;
  m["primary_ratio"]           = r.primaryRatio();
  m["ao_ratio"]                = r.aoRatio();
  m["hit_agreement"]           = c.agreement.fraction();
  for(const auto& [kind, cost] : {std::pair{"primary", &c.primaryCost}, std::pair{"ao", &c.aoCost}})
  {
    const std::string per          = std::string("_per_") + kind + "_ray";
    m["two_level_top_nodes" + per] = perRayOf(cost->topNodes, *cost);
    m["two_level_instances" + per] = perRayOf(cost->instances, *cost);
    m["two_level_nodes" + per]     = perRayOf(cost->nodes, *cost);
    m["two_level_triangles" + per] = perRayOf(cost->triangles, *cost);
  }
  m["cost_ratio_primary"]            = costRatio(c.primaryCost, flat.primaryCost, kPrimaryCostWeights);
  m["cost_ratio_ao"]                 = costRatio(c.aoCost, flat.aoCost, kAoCostWeights);
  m["hit_ties"]                      = c.agreement.ties;
  m["hit_edge_cracks"]               = c.agreement.edgeCracks;
  m["build"]["bottom_seconds"]       = c.bottom.seconds;
  m["build"]["top_seconds"]          = c.top.seconds;
  m["build"]["two_level_seconds"]    = c.bottom.seconds + c.top.seconds;
  m["build"]["bottom_bytes"]         = c.bottom.bytes;
  m["build"]["top_bytes"]            = c.top.bytes;
  m["build"]["counting_top_seconds"] = c.countingTop.seconds;
}

}  // namespace

json methodRecordJson(const MethodResult& r, const FlatFigures& flat)
{
  json m{{"method", r.method}, {"config", configJson(r.config)}};
  if(!r.source.empty())
    m["source"] = r.source;
  m["primary_mrays_flat"]             = r.primaryMraysFlat(flat);
  m["ao_mrays_flat"]                  = r.aoMraysFlat(flat);
  m["build"]                          = {{"flat_seconds", flat.build.seconds}, {"flat_bytes", flat.build.bytes}};
  m["mean_ao_flat"]                   = flat.totals.meanAo();
  m["flat_nodes_per_primary_ray"]     = perRayOf(flat.primaryCost.nodes, flat.primaryCost);
  m["flat_triangles_per_primary_ray"] = perRayOf(flat.primaryCost.triangles, flat.primaryCost);
  m["flat_nodes_per_ao_ray"]          = perRayOf(flat.aoCost.nodes, flat.aoCost);
  m["flat_triangles_per_ao_ray"]      = perRayOf(flat.aoCost.triangles, flat.aoCost);
  m["primary_mrays_two_level"]        = r.primaryMraysTwoLevel();
  m["ao_mrays_two_level"]             = r.aoMraysTwoLevel();
  m["mean_ao_two_level"]              = r.twoLevel.meanAo();
  clusterFields(m, r, flat);
  if(const TimedSamples& t = r.timing; !t.primaryRatio.empty())
  {
    m["repeats"]    = t.primaryRatio.size();
    m["spread"]     = {{"clustering_seconds", spreadJson(t.clusteringSeconds)},
                       {"primary_mrays_flat", spreadJson(t.primaryMraysFlat)},
                       {"ao_mrays_flat", spreadJson(t.aoMraysFlat)},
                       {"primary_mrays_two_level", spreadJson(t.primaryMraysTwoLevel)},
                       {"ao_mrays_two_level", spreadJson(t.aoMraysTwoLevel)},
                       {"primary_ratio", spreadJson(t.primaryRatio)},
                       {"ao_ratio", spreadJson(t.aoRatio)}};
    m["estimators"] = estimatorsJson(t);
    m["load"]       = {{"before", loadJson(t.loadBefore)}, {"after", loadJson(t.loadAfter)}};
  }
  return m;
}

namespace {

// A table cell: the value in `format`, or "-" for a figure flat has not.
std::string cell(std::optional<double> value, const char* format)
{
  if(!value)
    return "-";
  char s[32];
  std::snprintf(s, sizeof(s), format, *value);
  return s;
}

// The summary table's columns: the exact pierced counts (the same on every
// machine) before Embree's visits on this CPU, then the throughput ratios.
constexpr const char* kRowFormat = "%-11s %9s %6s %8s %8s %9s %10s %9s %9s %7s %8s %9s %10s\n";

std::string tableRow(const MethodResult& r, const FlatFigures& flat)
{
  std::optional<double> clusters, fill, saRatio, piercedPrimary, piercedAo, visitsPrimary, visitsAo, costPrimary,
      costAo;
  double sahRatio = 1.0, primaryRatio = 1.0, aoRatio = 1.0;  // flat against itself
  if(r.clusters)
  {
    const ClusterFigures& c = *r.clusters;
    clusters                = double(c.metrics.basic.clusterCount);
    fill                    = c.metrics.basic.fill;
    saRatio                 = c.metrics.basic.saRatio;
    sahRatio                = c.metrics.sahCostRatio;
    piercedPrimary          = c.piercedPerPrimaryRay;
    piercedAo               = c.piercedPerAoRay;
    visitsPrimary           = c.visitsPerPrimaryRay;
    visitsAo                = c.visitsPerAoRay;
    costPrimary             = costRatio(c.primaryCost, flat.primaryCost, kPrimaryCostWeights);
    costAo                  = costRatio(c.aoCost, flat.aoCost, kAoCostWeights);
    primaryRatio            = r.primaryRatio();
    aoRatio                 = r.aoRatio();
  }
  char line[512];
  std::snprintf(line, sizeof(line), kRowFormat, r.method.c_str(), cell(clusters, "%.0f").c_str(),
                cell(fill, "%.3f").c_str(), cell(saRatio, "%.3f").c_str(), cell(sahRatio, "%.3f").c_str(),
                cell(piercedPrimary, "%.3f").c_str(), cell(piercedAo, "%.3f").c_str(),
                cell(visitsPrimary, "%.3f").c_str(), cell(visitsAo, "%.3f").c_str(), cell(costPrimary, "%.3f").c_str(),
                cell(costAo, "%.3f").c_str(), cell(primaryRatio, "%.3f").c_str(), cell(aoRatio, "%.3f").c_str());
  return line;
}

// Every camera as --camera takes it, plus its aspect and hit fraction.
json camerasJson(const RunRecord& r)
{
  json        cameras = json::array();
  const float aspect  = float(r.trace.width) / float(std::max(1u, r.trace.height));
  for(size_t v = 0; v < r.cameras.size(); ++v)
  {
    const Camera& c = r.cameras[v];
    cameras.push_back({{"eye", c.position},
                       {"target", c.target},
                       {"up", c.up},
                       {"yfov_deg", degrees(c.yfov)},
                       {"aspect", aspect},
                       {"hit_fraction", v < r.hitFractions.size() ? r.hitFractions[v] : 0.0},
                       {"camera", cameraText(c)}});
  }
  return cameras;
}

}  // namespace

json configJson(const std::vector<ConfigValue>& config)
{
  json c = json::object();
  for(const ConfigValue& v : config)
    std::visit([&](const auto& value) { c[v.key] = value; }, v.value);
  return c;
}

json environmentJson(const Environment& env, int threads)
{
  return {{"cpu", env.cpu},
          {"hardware_threads", env.hardwareThreads},
          {"cpus", env.cpus},
          {"threads", threads},
          {"embree_version", env.embree},
          {"embree_isa", env.embreeIsa},
          {"embree_kernel", env.embreeKernel},
          {"compiler", env.compiler},
          {"git_commit", env.gitCommit},
          {"git_dirty", env.gitDirty}};
}

namespace {

// The model against the clock (model_check.hpp), per ray kind: the
// clustered methods' cost_ratio_* and their measured ratios with the
// default estimator's interval.
std::vector<std::pair<std::string, std::vector<Disagreement>>> modelChecks(const RunRecord& r)
{
  std::vector<ModelAndClock> primary, ao;
  for(const MethodResult& m : r.methods)
  {
    const TimedSamples& t = m.timing;
    if(!m.clusters || t.primaryFlat.repeats() == 0 || t.primaryFlat.repeats() != t.primaryTwoLevel.repeats())
      continue;
    primary.push_back({m.method, costRatio(m.clusters->primaryCost, r.flat.primaryCost, kPrimaryCostWeights),
                       estimateRatio(kDefaultTimingEstimator, t.primaryFlat, t.primaryTwoLevel)});
    if(t.aoFlat.repeats() > 0 && t.aoFlat.repeats() == t.aoTwoLevel.repeats())
      ao.push_back({m.method, costRatio(m.clusters->aoCost, r.flat.aoCost, kAoCostWeights),
                    estimateRatio(kDefaultTimingEstimator, t.aoFlat, t.aoTwoLevel)});
  }
  return {{"primary", disagreements(primary)}, {"AO", disagreements(ao)}};
}

json modelCheckJson(const RunRecord& r)
{
  json out{{"estimator", estimatorName(kDefaultTimingEstimator)},
           {"rule", "a pair disagrees when the model calls one method cheaper (lower cost_ratio) and the other's "
                    "slowest measured ratio is above its fastest"}};
  for(const auto& [kind, found] : modelChecks(r))
  {
    json pairs = json::array();
    for(const Disagreement& d : found)
      pairs.push_back({{"modelled_cheaper", d.cheaper.method},
                       {"measured_faster", d.dearer.method},
                       {"cost_ratios", {d.cheaper.modelled, d.dearer.modelled}},
                       {"throughput_ratios", {d.cheaper.measured.ratio, d.dearer.measured.ratio}}});
    out[kind == "AO" ? "ao" : "primary"] = {{"disagreements", pairs}, {"line", disagreementLine(kind, found)}};
  }
  return out;
}

}  // namespace

std::string runJson(const RunRecord& r)
{
  json methods = json::array();
  for(const MethodResult& m : r.methods)
    methods.push_back(methodRecordJson(m, r.flat));
  const Environment&        env         = r.environment;
  const std::vector<double> flatPrimary = flatPrimaryMrays(r.flat, r.methods), flatAo = flatAoMrays(r.flat, r.methods);
  json                      run{{"schema_version", 1},
           {"tool", "clusterlab"},
           {"version", env.version},
           {"command_line", r.commandLine},
           {"environment", environmentJson(env, r.threads)},
           {"scene",
                                 {{"name", r.sceneName},
                                  {"source", r.sceneSource},
                                  {"triangles", r.triangles},
                                  {"triangle_budget", r.triangleBudget ? json(r.triangleBudget) : json(nullptr)},
                                  {"vertices", r.vertices},
                                  {"bounds", boundsJson(r.bounds)}}},
           {"settings",
                                 {{"width", r.trace.width},
                                  {"height", r.trace.height},
                                  {"views", r.views},
                                  {"up", r.upAxis},
                                  {"camera_source", r.cameraSource},
                                  {"cameras", camerasJson(r)},
                                  {"ao_samples", r.trace.aoSamples},
                                  {"ao_distance", r.trace.aoDistance},
                                  {"packets", r.trace.packets},
                                  {"repeats", r.repeats},
                                  {"repeat_until", r.repeatUntil},
                                  {"max_repeats", r.maxRepeats},
                                  {"repeat_seconds", r.repeatSeconds},
                                  {"embree_config", r.embreeConfig}}},
           {"flat",
                                 {{"build_seconds", r.flat.build.seconds},
                                  {"memory_bytes", r.flat.build.bytes},
                                  {"primary_mrays", spreadOf(flatPrimary).median},
                                  {"ao_mrays", spreadOf(flatAo).median},
                                  {"spread", {{"primary_mrays", spreadJson(flatPrimary)}, {"ao_mrays", spreadJson(flatAo)}}},
                                  {"sah_cost", r.flat.sahCost},
                                  {"mean_ao", r.flat.totals.meanAo()}}},
           {"methods", methods},
           {"model_check", modelCheckJson(r)},
           {"images", imagesJson(r.images)},
           {"total_seconds", r.totalSeconds},
           {"load", {{"start", loadJson(r.loadAtStart)}, {"end", loadJson(r.loadAtEnd)}}}};
  return run.dump(2) + "\n";
}

json pointRecord(const std::string& sceneName, const MethodResult& result, const FlatFigures& flat)
{
  json point              = methodRecordJson(result, flat);
  point["scene"]          = sceneName;
  point["schema_version"] = 1;
  return point;
}

std::string pointJson(const std::string& sceneName, const MethodResult& result, const FlatFigures& flat)
{
  return pointRecord(sceneName, result, flat).dump();
}

namespace {

// How the times were taken, and the range of each method's ratios: what a
// reader needs to tell a difference from noise.
std::string timingLine(const RunRecord& r)
{
  size_t most = 0;
  for(const MethodResult& m : r.methods)
    most = std::max(most, m.timing.primaryRatio.size());
  if(most <= 1)
    return "times: one pass each (--repeat 1), no interval; cost: modelled, two-level/flat (lower is cheaper)\n";
  std::string text = std::string("times: ") + estimatorName(kDefaultTimingEstimator) + " over " +
                     std::to_string(r.repeats) +
                     " repeats of flat and each method back to back in alternating order (" +
                     estimatorSummary(kDefaultTimingEstimator) + "):";
  char part[200];
  for(const MethodResult& m : r.methods)
  {
    const size_t repeats = m.timing.primaryRatio.size();
    if(repeats == 0)
      continue;
    const RatioEstimate p = m.primaryEstimate(), a = m.aoEstimate();
    // --repeat-until: a method's own count where it differs from --repeat.
    const std::string made = repeats != r.repeats ? " (" + std::to_string(repeats) + " repeats)" : "";
    std::snprintf(part, sizeof(part), " %s%s P %.3f-%.3f AO %.3f-%.3f;", m.method.c_str(), made.c_str(), p.low, p.high,
                  a.low, a.high);
    text += part;
  }
  if(text.back() == ';')
    text.pop_back();
  return text +
         "\ncost: modelled, two-level/flat (lower is cheaper); 2L/flat: measured throughput (higher is faster)\n";
}

}  // namespace

std::string summaryTable(const RunRecord& r)
{
  std::string table;
  char        line[512];
  std::snprintf(line, sizeof(line), "clusterlab: %s (%u triangles), %ux%u, %zu view(s), %u AO rays per hit\n",
                r.sceneName.c_str(), r.triangles, r.trace.width, r.trace.height, r.views, r.trace.aoSamples);
  table += line;
  std::snprintf(line, sizeof(line), kRowFormat, "method", "clusters", "fill", "SA-ratio", "SAH/flat", "pierced/P",
                "pierced/AO", "visits/P", "visits/AO", "cost/P", "cost/AO", "P 2L/flat", "AO 2L/flat");
  table += line;
  for(const MethodResult& m : r.methods)
    table += tableRow(m, r.flat);
  for(size_t v = 0; v < r.cameras.size(); ++v)
  {
    std::snprintf(line, sizeof(line), "view %zu (%s): %.1f%% of primary rays hit; --camera %s\n", v + 1,
                  r.cameraSource.c_str(), 100.0 * (v < r.hitFractions.size() ? r.hitFractions[v] : 0.0),
                  cameraText(r.cameras[v]).c_str());
    table += line;
  }
  std::snprintf(line, sizeof(line), "flat: %.2f M primary rays/s, %.2f M AO rays/s; total %.1f s\n",
                spreadOf(flatPrimaryMrays(r.flat, r.methods)).median, spreadOf(flatAoMrays(r.flat, r.methods)).median,
                r.totalSeconds);
  table += line;
  table += timingLine(r);
  for(const auto& [kind, found] : modelChecks(r))
    if(const std::string line = disagreementLine(kind, found); !line.empty())
      table += line + "\n";
  return table;
}

std::string writeReport(const std::string& folder, const RunRecord& record)
{
  const fs::path out = folder;
  writeFileChecked(out / "run.json", runJson(record));
  const std::string table = summaryTable(record);
  writeFileChecked(out / "summary.txt", table + "command: " + record.commandLine + "\n");
  // One flat row per method, the columns of a sweep's points.csv: a run
  // loads into pandas like a sweep does.
  std::vector<json> rows;
  for(const MethodResult& method : record.methods)
    rows.push_back(pointRecord(record.sceneName, method, record.flat));
  writeFileChecked(out / "run.csv", recordsCsv(rows));
  for(const MethodResult& method : record.methods)
    if(method.clusters)
      writeFileChecked(out / (method.method + "_clusters.csv"), clusterTableCsv(method.clusterTable));
  return table;
}

}  // namespace clusterlab
