#include "tune/tune_report.hpp"

#include "base/checked_write.hpp"
#include "measure/run_arguments.hpp"

#include "cluster/methods.hpp"
#include "report/run_report.hpp"
#include "trace/environment.hpp"
#include "trace/views.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace clusterlab::tune {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string number(double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// A float for C: 0.1f, 0.0f (never "0f").
std::string floatLiteral(double value)
{
  std::string text = number(value);
  if(text.find_first_of(".e") == std::string::npos)
    text += ".0";
  return text + "f";
}

std::string settingsText(const ClusterSettings& s)
{
  return "cost_underfill " + number(s.underfill) + ", cost_overlap " + number(s.overlap) + " (min_size " +
         std::to_string(s.minSize) + ", max_size " + std::to_string(s.maxSize) + ")";
}

// A point's settings as clusterlib's config in run.json and points.jsonl.
json settingsJson(const ClusterSettings& s)
{
  return configJson(findMethod("clusterlib")->config(s));
}

json figuresJson(const std::vector<std::string>& names, const std::vector<SceneFigures>& figures)
{
  json scenes = json::object();
  for(size_t s = 0; s < figures.size(); ++s)
    scenes[names[s]] = {{"objective", figures[s].objective},
                        {"cluster_count", figures[s].clusters},
                        {"ao_ratio", figures[s].aoRatio},
                        {"clustering_seconds", figures[s].clusteringSeconds}};
  return scenes;
}

json pointJsonOf(const TuneOutcome& outcome, size_t i)
{
  if(i == kNone)
    return nullptr;
  const TunePoint& p = outcome.points[i];
  return {{"index", i},
          {"round", p.round},
          {"config", settingsJson(p.settings)},
          {"score", p.evaluation.value},
          {"feasible", p.evaluation.feasible},
          {"scenes", figuresJson(outcome.sceneNames, p.scenes)}};
}

json knobsJson(const std::vector<Knob>& knobs)
{
  json list = json::array();
  for(const Knob& k : knobs)
    list.push_back(
        {{"name", k.name}, {"start", k.start}, {"coarse", k.coarse}, {"lo", k.lo}, {"hi", k.hi}, {"step", k.step}});
  return list;
}

// The table of the default, the best and the baselines per scene: the
// objective, then what the best costs (clusters, clustering seconds) and the
// measured AO ratio.
std::string sceneTable(const TuneOutcome& outcome, const TunePoint& best)
{
  const TunePoint& start = outcome.points[0];
  char             line[512];
  std::snprintf(line, sizeof(line), "%-22s %9s %9s %9s %9s %9s %9s %9s %13s %15s %13s\n", "scene", "default", "best",
                "best/def", "morton", "index", "meshopt", "best/mort", "clusters", "clustering s", "AO 2L/flat");
  std::string table = line;
  for(size_t s = 0; s < outcome.sceneNames.size(); ++s)
  {
    const SceneFigures &d = start.scenes[s], &b = best.scenes[s];
    const auto          baseline = [&](const char* name) {
      for(const auto& [method, figures] : outcome.baselines[s])
        if(method == name)
          return figures.objective;
      return 0.0;
    };
    const double      morton   = baseline("morton");
    const std::string clusters = std::to_string(d.clusters) + "->" + std::to_string(b.clusters);
    char              seconds[64];
    std::snprintf(seconds, sizeof(seconds), "%.3g->%.3g", d.clusteringSeconds, b.clusteringSeconds);
    const std::string ao = number(d.aoRatio).substr(0, 5) + "->" + number(b.aoRatio).substr(0, 5);
    std::snprintf(line, sizeof(line), "%-22s %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %13s %15s %13s\n",
                  outcome.sceneNames[s].c_str(), d.objective, b.objective, b.objective / d.objective, morton,
                  baseline("index"), baseline("meshopt"), morton > 0 ? b.objective / morton : 0.0, clusters.c_str(),
                  seconds, ao.c_str());
    table += line;
  }
  return table;
}

std::string spreadText(const std::vector<double>& samples)
{
  const Spread s = spreadOf(samples);
  char         text[96];
  std::snprintf(text, sizeof(text), "%.3f (%.3f-%.3f)", s.median, s.min, s.max);
  return text;
}

// The verification's lines: per scene the median ratios with their ranges
// and the verdicts, then the decision in one line.
std::string verificationText(const TuneOptions& options, const TuneOutcome& outcome)
{
  if(outcome.verification.empty())
    return "verification: " + outcome.verifyNote + "\ndecision: " + outcome.decision + "\n";
  char head[256];
  std::snprintf(head, sizeof(head),
                "verification: %u rounds of default and best back to back (at most %u or %g s; stopped: %s), "
                "%.0f s; two-level/flat throughput, higher is faster, median (range); sequential sign test\n",
                outcome.verifyRoundsUsed, options.verifyRepeats, options.verifySeconds, outcome.verifyStopped.c_str(),
                outcome.verifySecondsUsed);
  std::string text = head;
  const auto  said = [](const Verdict& v) {
    return v.verdict == "cannot tell" && v.roundsMore > 0
                ? v.verdict + " (about " + std::to_string(v.roundsMore) + " more rounds at this share of wins)"
                : v.verdict;
  };
  for(size_t s = 0; s < outcome.verification.size(); ++s)
  {
    const TuneOutcome::SceneVerification& v = outcome.verification[s];
    char                                  line[768];
    std::snprintf(line, sizeof(line), "  %s: primary %s -> %s, %u-%u: %s; AO %s -> %s, %u-%u: %s\n",
                  outcome.sceneNames[s].c_str(), spreadText(v.defaultPrimary).c_str(),
                  spreadText(v.bestPrimary).c_str(), v.primary.wins, v.primary.losses, said(v.primary).c_str(),
                  spreadText(v.defaultAo).c_str(), spreadText(v.bestAo).c_str(), v.ao.wins, v.ao.losses,
                  said(v.ao).c_str());
    text += line;
  }
  text += "decision (" + outcome.decidedOn + " rays, the objective's): " + outcome.decision;
  if(!outcome.decisionCosts.empty())
    text += "; the best costs more: " + outcome.decisionCosts;
  return text + "\n";
}

json verdictJson(const Verdict& v, const std::vector<double>& defaults, const std::vector<double>& best)
{
  return {{"default", spreadJson(defaults)},
          {"best", spreadJson(best)},
          {"wins", v.wins},
          {"losses", v.losses},
          {"ties", v.ties},
          {"p", v.p},
          {"decided", v.decided},
          {"rounds_more", v.roundsMore},
          {"verdict", v.verdict}};
}

json verificationJson(const TuneOptions& options, const TuneOutcome& outcome)
{
  json scenes = json::array();
  for(size_t s = 0; s < outcome.verification.size(); ++s)
  {
    const TuneOutcome::SceneVerification& v = outcome.verification[s];
    scenes.push_back({{"scene", outcome.sceneNames[s]},
                      {"primary_ratio", verdictJson(v.primary, v.defaultPrimary, v.bestPrimary)},
                      {"ao_ratio", verdictJson(v.ao, v.defaultAo, v.bestAo)}});
  }
  char rule[512];
  std::snprintf(rule, sizeof(rule),
                "rounds of default and best back to back, alternating first; a round is won when the best's "
                "throughput ratio is higher; Wald's sequential probability ratio test on the signs, sized for a "
                "win share of %g, alpha %g, beta %g; stops when every scene is decided on the objective's rays",
                kEffectWinShare, kSequentialAlpha, kSequentialBeta);
  return {{"max_rounds", options.verifyRepeats},
          {"max_seconds", options.verifySeconds},
          {"rounds", outcome.verifyRoundsUsed},
          {"seconds", outcome.verifySecondsUsed},
          {"stopped", outcome.verifyStopped},
          {"rule", rule},
          {"note", outcome.verifyNote},
          {"decided_on", outcome.decidedOn},
          {"decision", outcome.decision},
          {"decision_costs", outcome.decisionCosts},
          {"scenes", scenes}};
}

}  // namespace

std::string runCommandFor(const std::string& scene, const ClusterSettings& s, const TuneOptions& options)
{
  RunOptions run = options.run;
  run.scene      = scene;
  run.cluster    = s;
  run.repeats    = RunOptions{}.repeats;  // the run's own default, not the search's
  return "clusterlab run " + runArguments(run);
}

std::string nvclusterInitializer(const ClusterSettings& s)
{
  const ClusterSettings none;
  std::string           text = "nvcluster_Config config{.minClusterSize = " + std::to_string(s.minSize) +
                     "u, .maxClusterSize = " + std::to_string(s.maxSize) + "u";
  if(s.maxVertices != 0)
    text += ", .maxClusterVertices = " + std::to_string(s.maxVertices) + "u";
  text += ", .costUnderfill = " + floatLiteral(s.underfill) + ", .costOverlap = " + floatLiteral(s.overlap);
  if(s.underfillVertices != none.underfillVertices)
    text += ", .costUnderfillVertices = " + floatLiteral(s.underfillVertices);
  if(s.presplit != 0)
    text += ", .preSplitThreshold = " + std::to_string(s.presplit) + "u";
  text += "};";
  if(s.adjacency != none.adjacency || s.maxVertices != 0)
    text += "  // with connections from nvcluster::makeTriangleConnections (" + adjacencyName(s.adjacency) + ")";
  else
    text += "  // C++20; in C, start from nvcluster_defaultConfig() and set these fields";
  return text;
}

std::string tuneSummary(const TuneOptions& options, const TuneOutcome& outcome)
{
  const TraceSettings& t      = options.run.trace;
  size_t               coarse = 0;
  for(const TunePoint& p : outcome.points)
    coarse += p.round == 0;
  std::string text = "clusterlab tune: " + std::to_string(outcome.sceneNames.size()) + " scene(s), " +
                     std::to_string(t.width) + "x" + std::to_string(t.height) + ", " +
                     std::to_string(options.run.views) + " view(s), " + std::to_string(t.aoSamples) +
                     " AO rays per hit; objective " + options.objective + "\n" + std::to_string(outcome.points.size()) +
                     " points (" + std::to_string(coarse) + " on the coarse grid), stopped: " + outcome.stopped + "\n";
  if(outcome.best == kNone)
    return text + "no point kept the cluster count within --max-clusters-ratio " + number(options.maxClustersRatio) +
           " of the default config's\n";
  const TunePoint& best  = outcome.points[outcome.best];
  const double     score = best.evaluation.value;
  text += "best: " + settingsText(best.settings) + "\n";
  char line[256];
  std::snprintf(line, sizeof(line), "score (geometric mean over the scenes of best/default): %.4f, %.2f%% lower than ",
                score, 100.0 * (1.0 - score));
  text += line + std::string("the default config ") + settingsText(options.run.cluster) + "\n";
  if(outcome.coarseBest != kNone)
    text += "coarse grid's best: " + settingsText(outcome.points[outcome.coarseBest].settings) + ", score " +
            number(outcome.points[outcome.coarseBest].evaluation.value) + "\n";
  text += sceneTable(outcome, best);
  text += "(objective per scene; the baselines at the best point's max size; AO 2L/flat: two-level/flat "
          "throughput, higher is faster, the search's timed repeats; the verification below uses the same ratio, "
          "over its own rounds)\n";
  text += verificationText(options, outcome);
  for(const std::string& scene : options.scenes)
    text += runCommandFor(scene, best.settings, options) + "\n";
  text += nvclusterInitializer(best.settings) + "\n";
  return text;
}

std::string tuneJson(const TuneOptions& options, const TuneOutcome& outcome)
{
  const Environment env    = currentEnvironment(options.run.embreeConfig);
  json              points = json::array();
  for(size_t i = 0; i < outcome.points.size(); ++i)
    points.push_back(pointJsonOf(outcome, i));
  json baselines = json::object();
  for(size_t s = 0; s < outcome.sceneNames.size(); ++s)
    for(const auto& [method, figures] : outcome.baselines[s])
      baselines[outcome.sceneNames[s]][method] = {{"objective", figures.objective},
                                                  {"cluster_count", figures.clusters},
                                                  {"ao_ratio", figures.aoRatio},
                                                  {"clustering_seconds", figures.clusteringSeconds}};
  const TraceSettings& t = options.run.trace;
  json                 tune{
      {"schema_version", 1},
      {"tool", "clusterlab"},
      {"kind", "tune"},
      {"version", env.version},
      {"command_line", options.run.commandLine},
      {"environment",
                       {{"cpu", env.cpu}, {"embree_isa", env.embreeIsa}, {"git_commit", env.gitCommit}, {"git_dirty", env.gitDirty}}},
      {"metric", options.objective},
      {"scenes", options.scenes},
      {"scene_names", outcome.sceneNames},
      {"settings",
                       {{"width", t.width},
                        {"height", t.height},
                        {"views", options.run.views},
                        {"ao_samples", t.aoSamples},
                        {"ao_distance", t.aoDistance},
                        {"packets", t.packets},
                        {"embree_config", options.run.embreeConfig}}},
      {"budget", options.budget},
      {"max_clusters_ratio", options.maxClustersRatio},
      {"max_clustering_seconds_ratio", options.maxClusteringSecondsRatio},
      {"verification", verificationJson(options, outcome)},
      {"knobs", knobsJson(outcome.knobs)},
      {"stopped", outcome.stopped},
      {"default", pointJsonOf(outcome, 0)},
      {"best", pointJsonOf(outcome, outcome.best)},
      {"coarse_best", pointJsonOf(outcome, outcome.coarseBest)},
      {"baselines", baselines},
      {"points", points}};
  if(outcome.best != kNone)
  {
    json commands = json::array();
    for(const std::string& scene : options.scenes)
      commands.push_back(runCommandFor(scene, outcome.points[outcome.best].settings, options));
    tune["run_commands"]     = commands;
    tune["nvcluster_config"] = nvclusterInitializer(outcome.points[outcome.best].settings);
  }
  return tune.dump(2) + "\n";
}

std::string writeTuneReport(const std::string& folder, const TuneOptions& options, const TuneOutcome& outcome)
{
  const std::string summary = tuneSummary(options, outcome);
  for(const auto& [name, text] :
      {std::pair{"tune.json", tuneJson(options, outcome)}, std::pair{"summary.txt", summary}})
  {
    writeFileChecked(fs::path(folder) / name, text);
  }
  return summary;
}

}  // namespace clusterlab::tune
