// clusterlab: measure what clusterings cost a ray tracer. The command line
// only: it fills RunOptions; run.cpp checks them (validateOptions) and runs.
#include "compare_command.hpp"
#include "interrupt.hpp"
#include "methods.hpp"
#include "run.hpp"
#include "tune_command.hpp"
#include "views.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <sstream>

namespace {

// What `clusterlab run` takes as text before it becomes RunOptions.
struct RunText
{
  std::string              methods = "clusterlib,morton,index";
  std::string              adjacency;
  std::vector<std::string> cameras;
};

// "none, edges, vertices", for the help and the error.
std::string adjacencyList()
{
  std::string list;
  for(const std::string& name : clusterlab::adjacencyNames())
    list += (list.empty() ? "" : ", ") + name;
  return list;
}

// " (LO to HI)": an option's accepted range (run.hpp), for its help text.
template <class T> std::string range(T lo, T hi)
{
  std::ostringstream text;
  text << " (" << lo << " to " << hi << ")";
  return text.str();
}

void addRunCommand(CLI::App& app, clusterlab::RunOptions& options, RunText& text)
{
  using namespace clusterlab;
  using namespace clusterlab::limits;
  text.adjacency = adjacencyName(options.cluster.adjacency);
  CLI::App* run =
      app.add_subcommand("run", "Cluster a scene, trace it, write a results folder (run.json, images, summary)");
  run->add_option("--scene", options.scene, "A built-in scene (clusterlab scenes) or a .gltf/.glb file")
      ->capture_default_str();
  run->add_option("--triangles", options.triangles,
                  "Triangle budget of a built-in scene" + range(kMinTriangles, kMaxTriangles))
      ->capture_default_str();
  run->add_option("--method", text.methods, "Comma-separated methods: " + listedMethodNames())->capture_default_str();
  run->add_option("--min-size", options.cluster.minSize, "clusterlib minClusterSize (at least 1)")
      ->capture_default_str();
  run->add_option("--max-size", options.cluster.maxSize, "Triangles per cluster at most (all methods; at least 1)")
      ->capture_default_str();
  run->add_option("--underfill", options.cluster.underfill, "clusterlib costUnderfill" + range(0.0f, kMaxCostWeight))
      ->capture_default_str();
  run->add_option("--overlap", options.cluster.overlap, "clusterlib costOverlap" + range(0.0f, kMaxCostWeight))
      ->capture_default_str();
  run->add_option("--presplit", options.cluster.presplit, "clusterlib preSplitThreshold (0: off)")
      ->capture_default_str();
  run->add_option("--max-vertices", options.cluster.maxVertices,
                  "Unique vertices per cluster at most (0: no limit; clusterlib, meshopt)")
      ->capture_default_str();
  run->add_option("--underfill-vertices", options.cluster.underfillVertices,
                  "clusterlib costUnderfillVertices" + range(0.0f, kMaxCostWeight))
      ->capture_default_str();
  run->add_option("--adjacency", text.adjacency, "clusterlib connection weights: " + adjacencyList())
      ->capture_default_str();
  run->add_option("--clusters", options.clustersFile, "Evaluate this .clu clustering instead of making one");
  run->add_option("--export-clusters", options.exportClusters, "Write METHOD.clu for each method run into this folder");
  run->add_option("--width", options.trace.width, "Image width" + range(1u, kMaxImageSide))->capture_default_str();
  run->add_option("--height", options.trace.height, "Image height" + range(1u, kMaxImageSide))->capture_default_str();
  run->add_option("--views", options.views,
                  "Automatic views" + range(1u, kMaxViews) +
                      ": 1 oblique, 2 + front, 3 + top; without it a glTF file's own cameras are used, all of them, "
                      "when it has any")
      ->capture_default_str();
  run->add_option("--camera", text.cameras,
                  "A view to trace instead of the automatic or glTF ones, as run.json's cameras record it: "
                  "ex,ey,ez,tx,ty,tz,ux,uy,uz,fovy_deg (eye, target, up, vertical field of view in degrees); "
                  "repeatable");
  run->add_option("--ao-samples", options.trace.aoSamples,
                  "Ambient-occlusion rays per primary hit" + range(0u, kMaxAoSamples))
      ->capture_default_str();
  run->add_option("--ao-distance", options.trace.aoDistance,
                  "AO ray length, as a fraction of the scene's diagonal" + range(0.0f, kMaxAoDistance))
      ->capture_default_str();
  run->add_flag("--packets", options.trace.packets,
                "Trace flat and two-level in packets of 4 rays (visit counts stay single rays)");
  run->add_option("--threads", options.trace.threads,
                  "Threads for clustering, builds and tracing, 0: all" + range(0, kMaxThreads))
      ->capture_default_str();
  run->add_option("--embree-config", options.embreeConfig,
                  "Appended to Embree's device configuration, e.g. isa=sse4.2 or verbose=1 (not threads; the ISA "
                  "Embree chose is in run.json's environment). Changes Embree's visits, never the exact pierced "
                  "counts");
  run->add_option("--out", options.out,
                  "Results folder (default: results/runs/SCENE-TIME); if it exists, empty or a previous results "
                  "folder, which is replaced");
  run->add_flag("!--no-images", options.images, "Skip the images");
  run->add_flag("--ignore-memory-estimate", options.ignoreMemoryEstimate,
                "Run even when the estimated memory exceeds the machine's");
}

}  // namespace

int main(int argc, char** argv)
{
  using namespace clusterlab;
  CLI::App app{
      "clusterlab: groups triangles into clusters for ray tracing and measures, with Embree, what the clusters "
      "cost a ray tracer against no clustering (flat) and naive clusterings."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");

  RunOptions options;
  RunText    text;
  addRunCommand(app, options, text);
  app.add_subcommand("scenes", "List the built-in scenes");
  const CompareCommand compare(app);
  const TuneCommand    tune(app);

  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e);
  }

  if(const int code = compare.runIfChosen(); code >= 0)
    return code;
  if(const int code = tune.runIfChosen(argc, argv); code >= 0)
    return code;
  if(app.got_subcommand("scenes"))
  {
    for(const BuiltinScene& s : builtinScenes())
      std::printf("%-10s %s\n", s.name, s.description);
    return 0;
  }

  try
  {
    options.methodsGiven   = app.get_subcommand("run")->count("--method") > 0;
    options.trianglesGiven = app.get_subcommand("run")->count("--triangles") > 0;
    options.viewsGiven     = app.get_subcommand("run")->count("--views") > 0;
    for(const std::string& camera : text.cameras)
      options.cameras.push_back(parseCamera(camera));
    options.methods.clear();
    std::stringstream list(text.methods);
    for(std::string m; std::getline(list, m, ',');)
      options.methods.push_back(m);
    const std::optional<Adjacency> adjacency = parseAdjacency(text.adjacency);
    if(!adjacency)
      throw std::runtime_error("unknown --adjacency '" + text.adjacency + "' (" + adjacencyList() + ")");
    options.cluster.adjacency = *adjacency;
    for(int i = 0; i < argc; ++i)
      options.commandLine += (i ? " " : "") + std::string(argv[i]);
    const std::string folder = runClusterlab(options);
    std::printf("results: %s\n", folder.c_str());
    return 0;
  }
  catch(const Interrupted& e)
  {
    std::fprintf(stderr, "clusterlab: %s\n", e.what());
    return 128 + e.signal();  // 130 for SIGINT, as a shell reports it
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "clusterlab: %s\n", e.what());
    return 1;
  }
}
