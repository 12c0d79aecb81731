#include "sweep.hpp"

#include "interrupt.hpp"
#include "report.hpp"
#include "sweep_folder.hpp"
#include "sweep_points.hpp"
#include "sweep_sheet.hpp"
#include "sweep_summary.hpp"
#include "timing.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// What one scene's shared work cost and how many points used it.
struct SceneTiming
{
  std::string scene;
  size_t      points         = 0;  // measured now
  double      prepareSeconds = 0, flatSeconds = 0, pointsSeconds = 0, sheetSeconds = 0;
};

json timingJson(const SceneTiming& t)
{
  // Without the sharing, every point would prepare the scene and measure
  // flat itself: that work, done points - 1 times more.
  const double repeats = t.points > 1 ? double(t.points - 1) : 0.0;
  return {{"scene", t.scene},
          {"points_measured", t.points},
          {"prepare_seconds", t.prepareSeconds},
          {"flat_seconds", t.flatSeconds},
          {"points_seconds", t.pointsSeconds},
          {"seconds_per_point", t.points ? t.pointsSeconds / double(t.points) : 0.0},
          {"sheet_seconds", t.sheetSeconds},
          {"flat_saved_seconds", t.flatSeconds * repeats},
          {"shared_saved_seconds", (t.prepareSeconds + t.flatSeconds) * repeats}};
}

std::string duration(double seconds)
{
  char      text[32];
  const int s = int(seconds + 0.5);
  if(s >= 60)
    std::snprintf(text, sizeof(text), "%dm%02ds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof(text), "%ds", s);
  return text;
}

// "sweep 3/25, about 1m20s left | " before the stages' messages (a
// terminal only: run.cpp's progress is quiet elsewhere).
class SweepProgress
{
public:
  explicit SweepProgress(size_t pending) : m_pending(pending) { show(); }
  ~SweepProgress()
  {
    setProgressPrefix("");
    if(isatty(STDERR_FILENO))
      std::fprintf(stderr, "\r\033[K");
  }
  void pointDone(double seconds)
  {
    ++m_done, m_seconds += seconds;
    show();
  }

private:
  void show() const
  {
    std::string prefix = "sweep " + std::to_string(m_done) + "/" + std::to_string(m_pending);
    if(m_done > 0)
      prefix += ", about " + duration(m_seconds / double(m_done) * double(m_pending - m_done)) + " left";
    setProgressPrefix(prefix + " | ");
  }
  size_t m_pending, m_done = 0;
  double m_seconds = 0;
};

// The fields of sweep.json every state of the folder has.
json sweepHeader(const SweepOptions& o, const json& grid, const json& shard, size_t gridPoints, size_t shardPoints)
{
  return {{"schema_version", 1},
          {"tool", "clusterlab"},
          {"kind", "sweep"},
          {"status", "running"},
          {"command_line", o.base.commandLine},
          {"environment", environmentJson(currentEnvironment(o.base.embreeConfig), usedThreads())},
          {"grid", grid},
          {"shard", shard},
          {"grid_points", gridPoints},
          {"shard_points", shardPoints},
          {"metric", o.metric},
          {"points_file", "points.jsonl"},
          {"csv_file", "points.csv"}};
}

// Re-measures the sheet's points of one scene with pictures and writes one
// sheet per method with more than one point; returns the file names.
std::vector<std::string> writeSheets(const std::string& folder, EmbreeDevice& device, const PreparedScene& scene,
                                     const FlatReference& flat, const SweepOptions& o,
                                     const std::vector<const SweepPoint*>& points,
                                     const std::map<std::string, json>&    records)
{
  std::vector<std::string> files;
  std::vector<std::string> methods;
  for(const SweepPoint* p : points)
    if(std::find(methods.begin(), methods.end(), p->method->name) == methods.end())
      methods.push_back(p->method->name);
  for(const std::string& method : methods)
  {
    std::vector<const SweepPoint*> ofMethod;
    std::vector<json>              recordsOfMethod;
    for(const SweepPoint* p : points)
      if(p->method->name == method && p->method->make != nullptr && records.count(p->key))
        ofMethod.push_back(p), recordsOfMethod.push_back(records.at(p->key));
    if(ofMethod.size() < 2)
      continue;
    const SheetSelection    selection = selectSheetRows(recordsOfMethod, o.metric);
    std::vector<SheetPoint> sheet;
    for(size_t k = 0; k < selection.rows.size(); ++k)
    {
      checkInterrupt();
      const size_t row     = selection.rows[k];
      RunOptions   options = pointOptions(o.base, *ofMethod[row]);
      options.images       = true;
      MethodResult result  = measureMethod(device, scene, flat, *ofMethod[row]->method, options);
      sheet.push_back(
          {recordsOfMethod[row], std::move(*result.pictures), row == selection.best, k < selection.corners});
    }
    files.push_back(writeSweepSheet(folder, sheet, varyingKnobs(recordsOfMethod), o.metric, o.base.trace));
  }
  return files;
}

void printSummary(const std::vector<SceneTiming>& timings, size_t records, const json& correlation)
{
  for(const SceneTiming& t : timings)
  {
    if(t.points == 0)
      continue;
    const json j = timingJson(t);
    std::printf("sweep: %s: %zu points measured in %.1f s (%.2f s per point); scene %.2f s and flat %.2f s made "
                "once: %.1f s saved\n",
                t.scene.c_str(), t.points, t.pointsSeconds, j["seconds_per_point"].get<double>(), t.prepareSeconds,
                t.flatSeconds, j["shared_saved_seconds"].get<double>());
  }
  std::printf("sweep: %zu points in points.jsonl\n%s", records, correlationTable(correlation).c_str());
}

}  // namespace

std::string runSweep(const SweepOptions& o)
{
  const auto           start = Clock::now();
  const InterruptGuard interrupts;
  if(findSweepMetric(o.metric) == nullptr)
    throw std::runtime_error("unknown --metric '" + o.metric + "' (" + sweepMetricNames() + ")");
  const std::vector<SweepPoint> grid = expandGrid(o.lists);
  validateGrid(grid, o.base);
  const json gridText  = gridJson(o.lists, o.base);
  const json shardText = {{"index", o.shard.index}, {"count", o.shard.count}};
  PointLines existing  = openSweepFolder(o.base.out, gridText, shardText, o.resume);

  std::map<std::string, const SweepPoint*> mine;
  for(const SweepPoint& p : grid)
    if(o.shard.holds(p.index))
      mine[p.key] = &p;
  std::map<std::string, json> records;
  for(json& r : existing.records)
  {
    const std::string key = recordKey(r);
    if(!mine.count(key) || records.count(key))
      throw std::runtime_error(o.base.out +
                               "/points.jsonl: a record that is not one of this shard's points or is "
                               "there twice (" +
                               key + ")");
    records[key] = std::move(r);
  }
  json sweep = sweepHeader(o, gridText, shardText, grid.size(), mine.size());
  writeSweepJson(o.base.out, sweep);

  const std::string        folder = o.base.out;
  PointWriter              writer((fs::path(folder) / "points.jsonl").string(), existing.wholeBytes);
  const ThreadLimit        threadLimit(o.base.trace.threads);
  EmbreeDevice             device(o.base.trace.threads, o.base.embreeConfig);
  const bool               sheets = o.base.images && o.shard.count == 1;
  SweepProgress            progress(mine.size() - records.size());
  std::vector<SceneTiming> timings;
  std::vector<std::string> sheetFiles;
  try
  {
    for(const std::string& sceneArgument : o.lists.scenes)
    {
      std::vector<const SweepPoint*> ofScene, pending;
      for(const SweepPoint& p : grid)
        if(p.scene == sceneArgument && o.shard.holds(p.index))
        {
          ofScene.push_back(&p);
          if(!records.count(p.key))
            pending.push_back(&p);
        }
      if(pending.empty() && !sheets)
        continue;
      checkInterrupt();
      SceneTiming timing;
      auto        clock         = Clock::now();
      RunOptions  sceneOptions  = o.base;
      sceneOptions.scene        = sceneArgument;
      const PreparedScene scene = prepareScene(sceneOptions);
      timing.scene              = scene.loaded.name;
      timing.prepareSeconds     = secondsSince(clock);
      clock                     = Clock::now();
      const FlatReference flat  = measureFlat(device, scene, o.base.trace, false);
      timing.flatSeconds        = secondsSince(clock);
      for(const SweepPoint* p : pending)
      {
        checkInterrupt();
        const auto pointStart     = Clock::now();
        RunOptions options        = pointOptions(o.base, *p);
        options.images            = false;
        const MethodResult result = measureMethod(device, scene, flat, *p->method, options);
        const std::string  line   = pointJson(scene.loaded.name, result, flat.figures);
        writer.append(line);
        records[p->key] = json::parse(line);
        timing.pointsSeconds += secondsSince(pointStart);
        ++timing.points;
        progress.pointDone(secondsSince(pointStart));
      }
      clock = Clock::now();
      if(sheets)
        for(const std::string& file : writeSheets(folder, device, scene, flat, o, ofScene, records))
          sheetFiles.push_back(file);
      timing.sheetSeconds = secondsSince(clock);
      timings.push_back(timing);
    }
    checkInterrupt();
  }
  catch(const Interrupted& e)
  {
    if(isatty(STDERR_FILENO))
      std::fprintf(stderr, "\r\033[K");
    std::fprintf(stderr,
                 "clusterlab: interrupted by SIG%s; %zu of %zu points kept in %s/points.jsonl (--resume "
                 "continues)\n",
                 e.signal() == SIGTERM ? "TERM" : "INT", records.size(), mine.size(), folder.c_str());
    throw;
  }
  setProgressPrefix("");

  std::vector<json> ordered;
  for(const SweepPoint& p : grid)
    if(records.count(p.key))
      ordered.push_back(records[p.key]);
  writePointsCsv((fs::path(folder) / "points.csv").string(), ordered);
  const json correlation = correlationSummary(ordered);
  json       sceneTimes  = json::array();
  double     flatSaved = 0, sharedSaved = 0;
  for(const SceneTiming& t : timings)
  {
    sceneTimes.push_back(timingJson(t));
    flatSaved += sceneTimes.back()["flat_saved_seconds"].get<double>();
    sharedSaved += sceneTimes.back()["shared_saved_seconds"].get<double>();
  }
  sweep["status"]      = "complete";
  sweep["correlation"] = correlation;
  sweep["sheets"]      = sheetFiles;
  sweep["timings"]     = {{"total_seconds", secondsSince(start)},
                          {"flat_saved_seconds", flatSaved},
                          {"shared_saved_seconds", sharedSaved},
                          {"scenes", sceneTimes}};
  writeSweepJson(folder, sweep);
  // plots: drawSweepPlots(folder, o.metric);
  printSummary(timings, ordered.size(), correlation);
  return folder;
}

}  // namespace clusterlab
