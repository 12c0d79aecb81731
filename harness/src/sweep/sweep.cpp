#include "sweep/sweep.hpp"

#include "base/cpu_pin.hpp"
#include "base/interrupt.hpp"
#include "base/machine_load.hpp"
#include "base/messages.hpp"
#include "base/metric_catalogue.hpp"
#include "base/progress.hpp"
#include "base/thread_limit.hpp"
#include "base/timing.hpp"
#include "measure/stages.hpp"
#include "records/sweep_folder.hpp"
#include "records/sweep_points.hpp"
#include "report/plots.hpp"
#include "report/run_report.hpp"
#include "sweep/sweep_sheet.hpp"
#include "sweep/sweep_summary.hpp"
#include "trace/embree_device.hpp"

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
// terminal only: base/progress.hpp is quiet elsewhere).
class SweepProgress
{
public:
  explicit SweepProgress(size_t pending) : m_pending(pending) { show(); }
  ~SweepProgress()
  {
    setProgressPrefix("");
    progressDone();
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
      MethodResult result  = measureMethod(device, scene, flat, *ofMethod[row]->method, options, &ofMethod[row]->file);
      sheet.push_back({recordsOfMethod[row], std::move(result.pictures->views.front()), row == selection.best,
                       k < selection.corners});
    }
    files.push_back(writeSweepSheet(folder, sheet, varyingKnobs(recordsOfMethod), o.metric, o.base.trace));
  }
  return files;
}

void printSummary(std::ostream& out, const std::vector<SceneTiming>& timings, size_t records, const json& correlation)
{
  for(const SceneTiming& t : timings)
  {
    if(t.points == 0)
      continue;
    const json j = timingJson(t);
    char       line[512];
    std::snprintf(line, sizeof(line),
                  "sweep: %s: %zu points measured in %.1f s (%.2f s per point); scene %.2f s and flat %.2f s made "
                  "once: %.1f s saved\n",
                  t.scene.c_str(), t.points, t.pointsSeconds, j["seconds_per_point"].get<double>(), t.prepareSeconds,
                  t.flatSeconds, j["shared_saved_seconds"].get<double>());
    out << line;
  }
  out << "sweep: " << records << " points in points.jsonl\n" << correlationTable(correlation);
}

// What a sweep knows while it runs.
struct SweepState
{
  std::vector<SweepPoint>                  grid;
  std::map<std::string, const SweepPoint*> mine;     // this shard's points by key
  std::map<std::string, json>              records;  // measured, by key
  std::vector<SceneTiming>                 timings;
  std::vector<std::string>                 sheets;
};

// The records --resume found, each one of this shard's points, once.
std::map<std::string, json>
resumedRecords(std::vector<json> found, const std::map<std::string, const SweepPoint*>& mine, const std::string& folder)
{
  std::map<std::string, json> records;
  for(json& r : found)
  {
    const std::string key = recordKey(r);
    if(!mine.count(key) || records.count(key))
      throw std::runtime_error(folder +
                               "/points.jsonl: a record that is not one of this shard's points, or is there "
                               "twice (" +
                               key + ")");
    records[key] = std::move(r);
  }
  return records;
}

// One scene: made once with its flat reference, then every pending point
// measured against it and appended, then the sheets (unsharded sweeps with
// images, which need the scene even when every point was measured before).
void measureScene(EmbreeDevice& device, const SweepOptions& o, const std::string& sceneArgument, SweepState& state,
                  PointWriter& writer, SweepProgress& progress)
{
  std::vector<const SweepPoint*> ofScene, pending;
  for(const SweepPoint& p : state.grid)
    if(p.scene == sceneArgument && o.shard.holds(p.index))
    {
      ofScene.push_back(&p);
      if(!state.records.count(p.key))
        pending.push_back(&p);
    }
  const bool sheets = o.base.images && o.shard.count == 1;
  if(pending.empty() && !sheets)
    return;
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
    const MethodResult result = measureMethod(device, scene, flat, *p->method, options, &p->file);
    const std::string  line   = pointJson(scene.loaded.name, result, flat.figures);
    writer.append(line);
    state.records[p->key] = json::parse(line);
    const double seconds  = secondsSince(pointStart);
    timing.pointsSeconds += seconds;
    ++timing.points;
    progress.pointDone(seconds);
  }
  clock = Clock::now();
  if(sheets)
    for(const std::string& file : writeSheets(o.base.out, device, scene, flat, o, ofScene, state.records))
      state.sheets.push_back(file);
  timing.sheetSeconds = secondsSince(clock);
  state.timings.push_back(timing);
}

// points.csv and the complete sweep.json, then the summary on `out`.
void finishSweep(std::ostream& out, const SweepOptions& o, const SweepState& state, json& sweep, double totalSeconds)
{
  std::vector<json> ordered;
  for(const SweepPoint& p : state.grid)
    if(state.records.count(p.key))
      ordered.push_back(state.records.at(p.key));
  writePointsCsv((fs::path(o.base.out) / "points.csv").string(), ordered);
  json   sceneTimes = json::array();
  double flatSaved = 0, sharedSaved = 0;
  for(const SceneTiming& t : state.timings)
  {
    sceneTimes.push_back(timingJson(t));
    flatSaved += sceneTimes.back()["flat_saved_seconds"].get<double>();
    sharedSaved += sceneTimes.back()["shared_saved_seconds"].get<double>();
  }
  sweep["status"]      = "complete";
  sweep["correlation"] = correlationSummary(ordered);
  sweep["sheets"]      = state.sheets;
  sweep["timings"]     = {{"total_seconds", totalSeconds},
                          {"flat_saved_seconds", flatSaved},
                          {"shared_saved_seconds", sharedSaved},
                          {"scenes", sceneTimes}};
  writeSweepJson(o.base.out, sweep);
  writeMetricCatalogue(o.base.out);
  printSummary(out, state.timings, ordered.size(), sweep["correlation"]);
}

}  // namespace

std::string runSweep(const SweepOptions& o, std::ostream& out, std::ostream& err)
{
  const auto           start = Clock::now();
  const InterruptGuard interrupts;
  const ProgressLine   progressLine;
  if(findSweepMetric(o.metric) == nullptr)
    throw std::runtime_error("unknown --metric '" + o.metric + "' (" + sweepMetricNames() + ")");
  SweepState state;
  state.grid = expandGrid(o.lists, o.maxPoints, "the sweep's grid");
  printWarnings(err, validateGrid(state.grid, o.base));
  const CpuPin             pin(o.base.pinCpus);  // before the folder: a refused pin leaves nothing behind
  const json               gridText  = gridJson(o.lists, o.base);
  const json               shardText = {{"index", o.shard.index}, {"count", o.shard.count}};
  std::vector<std::string> warnings;
  FolderLock               lock;
  PointLines               existing = openSweepFolder(o.base.out, gridText, shardText, o.resume, lock, warnings);
  printWarnings(err, warnings);
  for(const SweepPoint& p : state.grid)
    if(o.shard.holds(p.index))
      state.mine[p.key] = &p;
  state.records = resumedRecords(std::move(existing.records), state.mine, o.base.out);
  json sweep    = sweepHeader(o, gridText, shardText, state.grid.size(), state.mine.size());
  writeSweepJson(o.base.out, sweep);

  PointWriter       writer((fs::path(o.base.out) / "points.jsonl").string(), existing.wholeBytes);
  const ThreadLimit threadLimit(o.base.trace.threads);
  if(const auto busy = busyMachineWarning(loadBeforeRun(), usedThreads()))
    printWarnings(err, {*busy});
  EmbreeDevice device(o.base.trace.threads, o.base.embreeConfig);
  try
  {
    SweepProgress progress(state.mine.size() - state.records.size());
    for(const std::string& scene : o.lists.scenes)
      measureScene(device, o, scene, state, writer, progress);
    checkInterrupt();
  }
  catch(const Interrupted& e)
  {
    throw Interrupted(e.signal(), std::string("interrupted by SIG") + (e.signal() == SIGTERM ? "TERM" : "INT") + "; " +
                                      std::to_string(state.records.size()) + " of " +
                                      std::to_string(state.mine.size()) + " points kept in " + o.base.out +
                                      "/points.jsonl (--resume continues)");
  }
  // The plots of the whole grid (plot_sweep.py): unsharded sweeps, as the
  // sheets; a merged folder gets them from `sweep --resume` on it. Drawn
  // before sweep.json says "complete", which a plot that could not be
  // written (a full disk) must not let it say.
  if(o.base.images && o.shard.count == 1)
    if(const std::string skipped = drawSweepPlots(o.base.out, o.metric); !skipped.empty())
      printWarnings(err, {skipped});
  finishSweep(out, o, state, sweep, secondsSince(start));
  return o.base.out;
}

}  // namespace clusterlab
