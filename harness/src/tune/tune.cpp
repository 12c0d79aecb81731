#include "tune/tune.hpp"

#include "base/checked_write.hpp"
#include "base/cpu_pin.hpp"
#include "base/interrupt.hpp"
#include "base/json_csv.hpp"
#include "base/machine_load.hpp"
#include "base/messages.hpp"
#include "base/metric_catalogue.hpp"
#include "base/progress.hpp"
#include "base/results_folder.hpp"
#include "base/thread_limit.hpp"
#include "measure/options_check.hpp"
#include "measure/stages.hpp"
#include "report/plots.hpp"
#include "report/run_report.hpp"
#include "scene/scene_lookup.hpp"
#include "trace/embree_device.hpp"
#include "tune/tune_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace clusterlab::tune {
namespace {

namespace fs = std::filesystem;

// The run options of one scene: clusterlib and the baselines, at `settings`,
// without pictures (a tune draws none of a run's images).
RunOptions sceneRun(const TuneOptions& options, const std::string& scene, const ClusterSettings& settings)
{
  RunOptions run = options.run;
  run.scene      = scene;
  run.methods    = {"clusterlib", "morton", "index"};
  run.cluster    = settings;
  run.images     = false;
  run.out.clear();
  run.exportClusters.clear();
  run.clusterFiles.clear();
  return run;
}

// A scene with its flat reference, measured once for every point.
struct MeasuredScene
{
  PreparedScene prepared;
  FlatReference flat;
};

class Tuner
{
public:
  Tuner(const TuneOptions& options, const PointSink& sink)
      : m_options(options), m_sink(sink), m_device(options.run.trace.threads, options.run.embreeConfig)
  {
    for(size_t s = 0; s < options.scenes.size(); ++s)
    {
      checkInterrupt();
      progress("scene " + std::to_string(s + 1) + "/" + std::to_string(options.scenes.size()) + ": preparing");
      const RunOptions run   = sceneRun(options, options.scenes[s], options.run.cluster);
      MeasuredScene&   scene = m_scenes.emplace_back(MeasuredScene{prepareScene(run), {}});
      checkInterrupt();
      scene.flat = measureFlat(m_device, scene.prepared, run.trace, false);
    }
  }

  std::vector<std::string> sceneNames() const
  {
    std::vector<std::string> names;
    for(const MeasuredScene& s : m_scenes)
      names.push_back(s.prepared.loaded.name);
    return names;
  }

  // Every scene at `settings` with `method`, each result given to the sink.
  std::vector<SceneFigures> measure(const ClusterSettings& settings, const std::string& method)
  {
    std::vector<SceneFigures> figures;
    forEachScene(settings, method, 0, [&](const MeasuredScene& scene, const MethodResult& result) {
      m_sink(scene.prepared.loaded.name, result, scene.flat.figures);
      figures.push_back({objectiveValue(result, scene.flat.figures, m_options.objective),
                         result.clusters->metrics.basic.clusterCount, result.aoRatio(),
                         result.clusters->clusteringSeconds});
    });
    return figures;
  }

  // Every scene at `settings`, timed once against flat and kept out of
  // points.jsonl: the verification's rounds. {primary, AO} ratio per scene.
  std::vector<std::pair<double, double>> timeOnce(const ClusterSettings& settings)
  {
    std::vector<std::pair<double, double>> ratios;
    forEachScene(settings, "clusterlib", 1, [&](const MeasuredScene&, const MethodResult& result) {
      ratios.emplace_back(result.primaryRatio(), result.aoRatio());
    });
    return ratios;
  }

private:
  // Measures `method` at `settings` on every scene in turn, `repeats` timed
  // repeats (0: the tune's --repeat), and gives each result to `use`.
  template <class Use>
  void forEachScene(const ClusterSettings& settings, const std::string& method, uint32_t repeats, Use&& use)
  {
    for(size_t s = 0; s < m_scenes.size(); ++s)
    {
      checkInterrupt();
      RunOptions run = sceneRun(m_options, m_options.scenes[s], settings);
      if(repeats > 0)
        run.repeats = repeats;
      const MeasuredScene& scene = m_scenes[s];
      use(scene, measureMethod(m_device, scene.prepared, scene.flat, *findMethod(method), run));
    }
  }

  const TuneOptions&        m_options;
  const PointSink&          m_sink;
  EmbreeDevice              m_device;
  std::deque<MeasuredScene> m_scenes;  // never moved: each flat structure reads its scene's mesh
};

// The score and feasibility of `figures` against the default config's.
Evaluation evaluate(const std::vector<SceneFigures>& figures, const std::vector<SceneFigures>& defaults,
                    double maxClustersRatio, double maxClusteringSecondsRatio)
{
  std::vector<double> values, reference;
  bool                feasible = true;
  for(size_t s = 0; s < figures.size(); ++s)
  {
    values.push_back(figures[s].objective);
    reference.push_back(defaults[s].objective);
    if(maxClustersRatio > 0 && double(figures[s].clusters) > maxClustersRatio * double(defaults[s].clusters))
      feasible = false;
    if(maxClusteringSecondsRatio > 0 &&
       figures[s].clusteringSeconds > maxClusteringSecondsRatio * defaults[s].clusteringSeconds)
      feasible = false;
  }
  return {geometricMeanRatio(values, reference), feasible};
}

// The verification (verification.hpp): rounds of the default and the best
// back to back, alternating which goes first, until the sequential rule
// decides on every scene for the objective's ray kind, or a cap is reached.
void verifyBest(const TuneOptions& options, Tuner& tuner, TuneOutcome& outcome)
{
  // Unverified, the run still ends in one decision line.
  if(outcome.best == kNone || outcome.best == 0)
  {
    outcome.verifyNote =
        outcome.best == 0 ? "the default config is the best: nothing to verify" : "no feasible best: nothing to verify";
    outcome.decision = outcome.best == 0 ? "keep the default (no point searched models cheaper)"
                                         : "keep the default (no point searched meets the limits)";
    return;
  }
  if(options.verifyRepeats == 0)
  {
    outcome.verifyNote = "not verified (--verify-repeats 0)";
    outcome.decision   = "cannot tell (the clock was not asked: --verify-repeats 0)";
    return;
  }
  const ClusterSettings& defaults = outcome.points[0].settings;
  const ClusterSettings& best     = outcome.points[outcome.best].settings;
  const bool             primary  = options.objective.find("primary") != std::string::npos;
  outcome.decidedOn               = primary ? "primary" : "AO";
  outcome.verification.resize(outcome.sceneNames.size());
  const auto start   = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  outcome.verifyStopped = "the cap of " + std::to_string(options.verifyRepeats) + " rounds";
  for(uint32_t r = 0; r < options.verifyRepeats; ++r)
  {
    for(const bool bestFirst : {r % 2 == 1, r % 2 == 0})
    {
      progress("verifying the best against the default, round " + std::to_string(r + 1) + " of at most " +
               std::to_string(options.verifyRepeats) + (bestFirst ? ", best" : ", default"));
      const auto ratios = tuner.timeOnce(bestFirst ? best : defaults);
      for(size_t s = 0; s < ratios.size(); ++s)
      {
        TuneOutcome::SceneVerification& v = outcome.verification[s];
        (bestFirst ? v.bestPrimary : v.defaultPrimary).push_back(ratios[s].first);
        (bestFirst ? v.bestAo : v.defaultAo).push_back(ratios[s].second);
      }
    }
    outcome.verifyRoundsUsed = r + 1;
    bool decided             = true;
    for(TuneOutcome::SceneVerification& v : outcome.verification)
    {
      v.primary = sequentialVerdict(v.defaultPrimary, v.bestPrimary);
      v.ao      = sequentialVerdict(v.defaultAo, v.bestAo);
      decided   = decided && (primary ? v.primary : v.ao).decided;
    }
    if(decided)
    {
      outcome.verifyStopped = "decided";
      break;
    }
    if(elapsed() > options.verifySeconds)
    {
      char text[96];
      std::snprintf(text, sizeof(text), "the cap of %g s", options.verifySeconds);
      outcome.verifyStopped = text;
      break;
    }
  }
  outcome.verifySecondsUsed = elapsed();
  std::vector<Verdict> verdicts;
  for(const TuneOutcome::SceneVerification& v : outcome.verification)
    verdicts.push_back(primary ? v.primary : v.ao);
  outcome.decision = decisionOf(verdicts);

  // What the best costs besides its trace: more clusters, slower clustering.
  std::string costs;
  for(size_t s = 0; s < outcome.sceneNames.size(); ++s)
  {
    const SceneFigures& d = outcome.points[0].scenes[s];
    const SceneFigures& b = outcome.points[outcome.best].scenes[s];
    char                text[192];
    if(d.clusters > 0 && double(b.clusters) > kNotedClustersRatio * double(d.clusters))
    {
      std::snprintf(text, sizeof(text), "%s%s: %+.0f%% clusters", costs.empty() ? "" : "; ",
                    outcome.sceneNames[s].c_str(), 100.0 * (double(b.clusters) / double(d.clusters) - 1.0));
      costs += text;
    }
    if(d.clusteringSeconds > 0 && b.clusteringSeconds > kNotedClusteringSecondsRatio * d.clusteringSeconds)
    {
      std::snprintf(text, sizeof(text), "%s%s: clusters %.1fx slower", costs.empty() ? "" : "; ",
                    outcome.sceneNames[s].c_str(), b.clusteringSeconds / d.clusteringSeconds);
      costs += text;
    }
  }
  outcome.decisionCosts = costs;
}

std::string describePoint(const std::vector<Knob>& knobs, const Point& point)
{
  std::string text;
  for(size_t i = 0; i < knobs.size(); ++i)
  {
    char value[64];
    std::snprintf(value, sizeof(value), "%s %g", knobs[i].name.c_str(), point[i]);
    text += (i ? ", " : "") + std::string(value);
  }
  return text;
}

}  // namespace

std::vector<std::string> validateTuneOptions(const TuneOptions& options)
{
  if(options.scenes.empty())
    throw std::runtime_error("--scene lists no scene");
  if(options.scenes.size() > kMaxScenes)
    throw std::runtime_error("--scene lists more than " + std::to_string(kMaxScenes) + " scenes");
  // Points are keyed by the scene's name: two spellings of one file, two
  // files of one name or a built-in and a file named after it would share
  // keys (and compare and merge refuse such a points.jsonl later).
  for(size_t s = 0; s < options.scenes.size(); ++s)
    for(size_t t = 0; t < s; ++t)
      if(sceneNameOf(options.scenes[t]) == sceneNameOf(options.scenes[s]))
        throw std::runtime_error("--scene lists two scenes named '" + sceneNameOf(options.scenes[s]) + "' ('" +
                                 options.scenes[t] + "' and '" + options.scenes[s] +
                                 "'): results are keyed by the scene's name, so each must be measured once");
  if(!isObjective(options.objective))
    throw std::runtime_error("unknown --objective '" + options.objective + "' (" + objectiveNames() + ")");
  if(options.budget < 1 || options.budget > kMaxBudget)
    throw std::runtime_error("--budget must be 1 to " + std::to_string(kMaxBudget) + " (got " +
                             std::to_string(options.budget) + ")");
  if(!(options.maxClustersRatio >= 0 && options.maxClustersRatio <= kMaxClustersRatio))
    throw std::runtime_error("--max-clusters-ratio must be 0 (no bound) to " + std::to_string(int(kMaxClustersRatio)));
  if(!(options.maxClusteringSecondsRatio >= 0 && options.maxClusteringSecondsRatio <= kMaxClustersRatio))
    throw std::runtime_error("--max-clustering-seconds-ratio must be 0 (no bound) to " +
                             std::to_string(int(kMaxClustersRatio)));
  if(!(options.verifySeconds > 0) || options.verifySeconds > kMaxVerifySeconds)
    throw std::runtime_error("--verify-seconds must be above 0 and at most " + std::to_string(int(kMaxVerifySeconds)));
  if(options.verifyRepeats > kMaxVerifyRepeats)
    throw std::runtime_error("--verify-repeats must be 0 (no verification) to " + std::to_string(kMaxVerifyRepeats));
  std::vector<std::string> warnings;
  for(const std::string& scene : options.scenes)
    for(std::string& w : validateOptions(sceneRun(options, scene, options.run.cluster)).warnings)
      warnings.push_back(std::move(w));
  return warnings;
}

std::vector<Knob> tuneKnobs(const ClusterSettings& d, bool sizes)
{
  const double      maxWeight = limits::kMaxCostWeight;
  std::vector<Knob> knobs{{"cost_underfill", d.underfill, {0.0, 0.1, 0.3, 1.0}, 0.0, maxWeight, 0.005},
                          {"cost_overlap", d.overlap, {0.0, 0.1, 0.3, 1.0}, 0.0, maxWeight, 0.005}};
  if(sizes)
  {
    const double given = d.maxSize;
    knobs.push_back({"max_size",
                     given,
                     {std::max(1.0, std::floor(given / 2)), given * 2},
                     std::min(given, 8.0),
                     std::max(given, 1024.0),
                     1.0});
  }
  return knobs;
}

ClusterSettings settingsAt(const ClusterSettings& defaults, const std::vector<Knob>& knobs, const Point& point)
{
  ClusterSettings s = defaults;
  for(size_t i = 0; i < knobs.size(); ++i)
  {
    if(knobs[i].name == "cost_underfill")
      s.underfill = float(point[i]);
    else if(knobs[i].name == "cost_overlap")
      s.overlap = float(point[i]);
    else if(knobs[i].name == "max_size")
    {
      s.maxSize = uint32_t(point[i]);
      // min_size keeps its ratio to max_size (32 of 128 stays a quarter).
      s.minSize = std::clamp(uint32_t(std::lround(double(defaults.minSize) * point[i] / double(defaults.maxSize))), 1u,
                             s.maxSize);
    }
  }
  return s;
}

double geometricMeanRatio(const std::vector<double>& values, const std::vector<double>& reference)
{
  if(values.empty() || values.size() != reference.size())
    throw std::runtime_error("tune: no scene to score");
  double logSum = 0;
  for(size_t i = 0; i < values.size(); ++i)
  {
    if(!(reference[i] > 0) || !std::isfinite(reference[i]) || !(values[i] >= 0) || !std::isfinite(values[i]))
      throw std::runtime_error("tune: the objective of scene " + std::to_string(i + 1) +
                               " is zero or not finite at the default config; choose another --objective");
    logSum += std::log(std::max(values[i], 1e-300) / reference[i]);
  }
  return std::exp(logSum / double(values.size()));
}

TuneOutcome tuneScenes(const TuneOptions& options, const PointSink& sink)
{
  Tuner       tuner(options, sink);
  TuneOutcome outcome;
  outcome.sceneNames               = tuner.sceneNames();
  outcome.knobs                    = tuneKnobs(options.run.cluster, options.tuneSizes);
  const ClusterSettings& defaults  = options.run.cluster;
  auto                   objective = [&](const Point& point) {
    TunePoint p{settingsAt(defaults, outcome.knobs, point), {}, {}, 0};
    progress("point " + std::to_string(outcome.points.size() + 1) + "/" + std::to_string(options.budget) + ": " +
                               describePoint(outcome.knobs, point));
    p.scenes = tuner.measure(p.settings, "clusterlib");
    // The search tries the default config first: the reference of every score.
    p.evaluation = evaluate(p.scenes, outcome.points.empty() ? p.scenes : outcome.points[0].scenes,
                                              options.maxClustersRatio, options.maxClusteringSecondsRatio);
    outcome.points.push_back(p);
    return p.evaluation;
  };
  const SearchResult search = tune::search(outcome.knobs, options.budget, objective);
  for(size_t i = 0; i < search.trials.size(); ++i)
    outcome.points[i].round = search.trials[i].round;
  outcome.best                 = search.best;
  outcome.coarseBest           = search.coarseBest;
  outcome.stopped              = search.stopped;
  const ClusterSettings& sizes = outcome.points[outcome.best == kNone ? 0 : outcome.best].settings;
  outcome.baselines.resize(outcome.sceneNames.size());
  for(const char* method : {"morton", "index", "meshopt"})
  {
    progress(std::string("baseline ") + method);
    const std::vector<SceneFigures> figures = tuner.measure(sizes, method);
    for(size_t s = 0; s < figures.size(); ++s)
      outcome.baselines[s].emplace_back(method, figures[s]);
  }
  verifyBest(options, tuner, outcome);
  progressDone();
  return outcome;
}

std::string runTune(const TuneOptions& options, const std::string& out, std::ostream& text, std::ostream& err)
{
  const InterruptGuard interrupts;
  const ProgressLine   progressLine;
  printWarnings(err, validateTuneOptions(options));
  ResultsFolder folder(out, options.scenes.size() == 1 ? "tune-" + sceneNameOf(options.scenes[0]) : "tune");
  printWarnings(err, folder.strayTemporaries());
  const CpuPin      pin(options.run.pinCpus);
  const ThreadLimit threadLimit(options.run.trace.threads);
  if(const auto busy = busyMachineWarning(loadBeforeRun(), usedThreads()))
    printWarnings(err, {*busy});
  std::ofstream               points(folder.temporary() / "points.jsonl");
  std::vector<nlohmann::json> records;  // points.csv's rows, as a sweep writes them
  const PointSink             sink = [&points, &records, &folder](const std::string& scene, const MethodResult& result,
                                                      const FlatFigures& flat) {
    records.push_back(pointRecord(scene, result, flat));
    points << records.back().dump() << "\n" << std::flush;  // a whole line at a time
    if(!points)
      throw std::runtime_error((folder.temporary() / "points.jsonl").string() + ": cannot write");
  };
  const TuneOutcome outcome = tuneScenes(options, sink);
  points.close();
  if(!points)
    throw std::runtime_error((folder.temporary() / "points.jsonl").string() + ": cannot write");
  writeFileChecked(folder.temporary() / "points.csv", recordsCsv(records));
  text << writeTuneReport(folder.temporary().string(), options, outcome);
  writeMetricCatalogue(folder.temporary().string());
  if(options.pictures)
    if(const std::string skipped = drawSweepPlots(folder.temporary().string(), options.objective); !skipped.empty())
      printWarnings(err, {skipped});
  checkInterrupt();
  return folder.commit().string();
}

}  // namespace clusterlab::tune
