#include "cli/run_command.hpp"

#include "base/build_features.hpp"
#include "base/cpu_pin.hpp"
#include "base/timing_estimators.hpp"
#include "cli/terminal.hpp"

#include "cluster/methods.hpp"
#include "measure/options_check.hpp"
#include "measure/run_arguments.hpp"
#include "report/replay.hpp"
#include "trace/views.hpp"

#include <sstream>
#include <stdexcept>

namespace clusterlab {
namespace {

// One knob: bound to `value` for a run, to `list` (starting as the run's
// default) for a sweep.
template <class T>
void addKnob(CLI::App& command, const std::string& name, T& value, std::vector<T>& list, const std::string& help,
             OptionSet set)
{
  if(set != OptionSet::sweep)
  {
    command.add_option(name, value, help)->capture_default_str();
    return;
  }
  list = {value};
  std::ostringstream shown;
  shown << value;
  command.add_option(name, list, help + "; a comma-separated list")->delimiter(',')->default_str(shown.str());
}

std::vector<std::string> split(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream        list(text);
  for(std::string part; std::getline(list, part, ',');)
    parts.push_back(part);
  return parts;
}

// The options --replay may be given with: where the results go and how
// fast, never what is measured.
bool replayMayAdd(const std::string& option)
{
  for(const char* name : {"--replay", "--out", "--no-images", "--threads", "--pin", "--export-clusters",
                          "--ignore-memory-estimate", "--help"})
    if(option == name)
      return true;
  return false;
}

// The run --replay FILE asks for: FILE's options, with the few additions.
RunOptions replayedOptions(const CLI::App& run, const RunOptions& given, const RunText& text)
{
  for(const CLI::Option* option : run.get_options())
    if(option->count() > 0 && !replayMayAdd(option->get_name()))
      throw std::runtime_error("--replay reruns what " + text.replay + " records; " + option->get_name() +
                               " cannot be given with it");
  RunOptions o           = replayOptions(text.replay);
  o.out                  = given.out;
  o.exportClusters       = given.exportClusters;
  o.ignoreMemoryEstimate = given.ignoreMemoryEstimate;
  o.images               = o.images && given.images;
  if(run.count("--threads") > 0)
    o.trace.threads = given.trace.threads;
  o.pinCpus = given.pinCpus;
  return o;
}

}  // namespace

std::string adjacencyList()
{
  std::string list;
  for(const std::string& name : adjacencyNames())
    list += (list.empty() ? "" : ", ") + name;
  return list;
}

void addRunOptions(CLI::App& command, RunOptions& options, RunText& text, OptionSet set)
{
  using namespace limits;
  text.adjacency        = adjacencyName(options.cluster.adjacency);
  KnobLists&       l    = text.lists;
  ClusterSettings& c    = options.cluster;
  const bool       tune = set == OptionSet::tune, run = set == OptionSet::run;
  if(!tune)
    addKnob(command, option::kScene, options.scene, l.scenes,
            "A built-in scene (clusterlab scenes) or a .gltf/.glb file", set);
  command
      .add_option(option::kTriangles, options.triangles,
                  "Triangle budget of a built-in scene" + rangeText(kMinTriangles, kMaxTriangles))
      ->capture_default_str();
  if(!tune)
    command.add_option(option::kMethod, text.methods, "Comma-separated methods: " + listedMethodNames())
        ->capture_default_str();
  addKnob(command, knob::kMinSize.option, c.minSize, l.minSize, "clusterlib minClusterSize (at least 1)", set);
  addKnob(command, knob::kMaxSize.option, c.maxSize, l.maxSize,
          std::string("Triangles per cluster at most (all methods; at least 1)") +
              (tune ? "; with --tune-sizes, where the search starts" : ""),
          set);
  if(!tune)
  {
    addKnob(command, knob::kUnderfill.option, c.underfill, l.underfill,
            "clusterlib costUnderfill" + rangeText(0.0f, kMaxCostWeight), set);
    addKnob(command, knob::kOverlap.option, c.overlap, l.overlap,
            "clusterlib costOverlap" + rangeText(0.0f, kMaxCostWeight), set);
  }
  addKnob(command, knob::kPresplit.option, c.presplit, l.presplit, "clusterlib preSplitThreshold (0: off)", set);
  addKnob(command, knob::kMaxVertices.option, c.maxVertices, l.maxVertices,
          "Unique vertices per cluster at most (0: no limit; clusterlib, meshopt)", set);
  addKnob(command, knob::kUnderfillVertices.option, c.underfillVertices, l.underfillVertices,
          "clusterlib costUnderfillVertices" + rangeText(0.0f, kMaxCostWeight), set);
  addKnob(command, knob::kAdjacency.option, text.adjacency, l.adjacency,
          "clusterlib connection weights: " + adjacencyList(), set);
  if(!tune)
  {
    const std::string runOnly = run ? "" : "Refused by sweep (run only): ";
    command.add_option(option::kClusters, text.clusters,
                       std::string("NAME=FILE: measure the clustering of this .clu file (doc/clu-format.md) as the "
                                   "method NAME, after the --method methods (without --method, alone; in a sweep, one "
                                   "point per scene); repeatable. A bare FILE is named \"file\""));
    command.add_option("--export-clusters", options.exportClusters,
                       runOnly + "Write METHOD.clu for each method run into this folder");
  }
  command.add_option(option::kWidth, options.trace.width, "Image width" + rangeText(1u, kMaxImageSide))
      ->capture_default_str();
  command.add_option(option::kHeight, options.trace.height, "Image height" + rangeText(1u, kMaxImageSide))
      ->capture_default_str();
  command
      .add_option(option::kViews, options.views,
                  "Automatic views" + rangeText(1u, kMaxViews) +
                      ": 1 oblique, 2 + front, 3 + top; without it a glTF file's own cameras are used, all of them, "
                      "when it has any")
      ->capture_default_str();
  command
      .add_option(option::kUp, text.up,
                  "The scene's up axis for the automatic views: x, y (glTF's convention) or z; \"top\" looks down "
                  "it. A view that would show the scene on less than 10% of its pixels is turned to see it, and "
                  "says so")
      ->capture_default_str();
  command.add_option(option::kCamera, text.cameras,
                     "A view to trace instead of the automatic or glTF ones, as run.json's cameras record it: "
                     "ex,ey,ez,tx,ty,tz,ux,uy,uz,fovy_deg (eye, target, up, vertical field of view in degrees); "
                     "repeatable");
  command
      .add_option(option::kAoSamples, options.trace.aoSamples,
                  "Ambient-occlusion rays per primary hit" + rangeText(0u, kMaxAoSamples))
      ->capture_default_str();
  command
      .add_option(option::kAoDistance, options.trace.aoDistance,
                  "AO ray length, as a fraction of the scene's diagonal" + rangeText(0.0f, kMaxAoDistance))
      ->capture_default_str();
  command
      .add_option(option::kPackets, options.trace.packets,
                  "Rays per Embree call for flat and two-level: 1 (single rays), 4, 8 or 16 (rtcIntersect4/8/16, "
                  "rtcOccluded4/8/16); changes only the timing: visit counts always use single rays")
      ->capture_default_str();
  command
      .add_option(option::kThreads, options.trace.threads,
                  "Threads for clustering, builds and tracing, 0: all" + rangeText(0, kMaxThreads))
      ->capture_default_str();
  command.add_option(option::kPin, text.pin,
                     "Keep the threads on these CPUs, e.g. 0,1 or 2-3 (Linux), so that timed runs on a shared "
                     "machine are compared on the same cores; run.json's environment records the CPUs used");
  if(!run)
    options.repeats = 1;
  command
      .add_option(option::kRepeat, options.repeats,
                  std::string("Timed repeats of every method, each tracing flat and the method back to back in "
                              "alternating order; the ratios are the ") +
                      estimatorName(kDefaultTimingEstimator) + " estimate over them (" +
                      estimatorSummary(kDefaultTimingEstimator) + "), the other estimators in the results" +
                      rangeText(1u, kMaxRepeats) + (run ? "" : "; per point: the many points make the trend"))
      ->capture_default_str();
  command
      .add_option(option::kRepeatUntil, options.repeatUntil,
                  "After --repeat, repeat on until each ratio's interval (primary and AO) is within this share of "
                  "it, e.g. 0.01; 0: exactly --repeat (0 to 1)")
      ->capture_default_str();
  command
      .add_option(option::kMaxRepeats, options.maxRepeats,
                  "With --repeat-until: at most this many repeats per method" + rangeText(1u, kMaxRepeats))
      ->capture_default_str();
  command
      .add_option(option::kRepeatSeconds, options.repeatSeconds,
                  "With --repeat-until: no new repeat after this many seconds of a method's timing (0 to 86400)")
      ->capture_default_str();
  command.add_option(option::kEmbreeConfig, options.embreeConfig,
                     "Appended to Embree's device configuration, e.g. isa=sse4.2 or verbose=1 (not threads; the ISA "
                     "Embree chose is in run.json's environment). Changes Embree's visits, never the exact pierced "
                     "counts");
  command.add_flag("--ignore-memory-estimate", options.ignoreMemoryEstimate,
                   "Run even when the estimated memory exceeds the machine's");
  if(tune)
    return;
  command.add_option("--out", options.out,
                     run ? "Results folder (default: results/runs/SCENE-TIME); if it exists, empty or a previous "
                           "results folder, which is replaced"
                         : "The sweep's folder (required): absent or empty, or with --resume a sweep of the same grid");
  // The command writes images unless told not to, in every build: one
  // without OpenImageIO refuses to run without --no-images, and says why.
  options.images = true;
  command.add_flag("!--no-images", options.images,
                   kImagesBuilt ? "Skip the images"
                                : "Skip the images; required: this build has no OpenImageIO (CLUSTERLAB_IMAGES=OFF)");
  if(run)
    command.add_option("--replay", text.replay,
                       "Rerun what this run.json recorded (scene, methods, knobs, cameras, rays, threads); only --out, "
                       "--no-images, --threads, --export-clusters and --ignore-memory-estimate may be added");
}

void finishRunOptions(const CLI::App& command, RunOptions& options, const RunText& text, int argc, char** argv)
{
  // Not every command has every option (tune has no --method).
  const auto given = [&](const char* name) {
    const CLI::Option* o = command.get_option_no_throw(name);
    return o != nullptr && o->count() > 0;
  };
  options.methodsGiven   = given(option::kMethod);
  options.trianglesGiven = given(option::kTriangles);
  options.viewsGiven     = given(option::kViews);
  options.cameras.clear();
  for(const std::string& camera : text.cameras)
    options.cameras.push_back(parseCamera(camera));
  if(given(option::kClusters))
  {
    options.clusterFiles.clear();
    for(const std::string& clusters : text.clusters)
      options.clusterFiles.push_back(parseNamedClusters(clusters));
  }
  options.pinCpus.clear();
  if(given(option::kPin))
    options.pinCpus = parseCpuList(text.pin);
  const std::optional<UpAxis> up = parseUpAxis(text.up);
  if(!up)
    throw std::runtime_error(std::string(option::kUp) + " '" + text.up + "': x, y or z");
  options.up      = *up;
  options.methods = split(text.methods);
  if(given(option::kClusters) && !given(option::kMethod))
    options.methods.clear();  // --clusters alone: the files alone
  const std::optional<Adjacency> adjacency = parseAdjacency(text.adjacency);
  if(!adjacency)
    throw std::runtime_error(std::string("unknown ") + knob::kAdjacency.option + " '" + text.adjacency + "' (" +
                             adjacencyList() + ")");
  options.cluster.adjacency = *adjacency;
  if(!text.replay.empty())
    options = replayedOptions(command, options, text);
  options.commandLine = joinedCommandLine(argc, argv);
}

}  // namespace clusterlab
