// clusterlab: measure what clusterings cost a ray tracer. The command line
// only: it fills RunOptions; run.cpp checks them (validateOptions) and runs.
#include "methods.hpp"
#include "run.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <sstream>

namespace {

// What `clusterlab run` takes as text before it becomes RunOptions.
struct RunText
{
  std::string methods = "clusterlib,morton,index";
  std::string adjacency;
};

void addRunCommand(CLI::App& app, clusterlab::RunOptions& options, RunText& text)
{
  using namespace clusterlab;
  text.adjacency = adjacencyName(options.cluster.adjacency);
  CLI::App* run =
      app.add_subcommand("run", "Cluster a scene, trace it, write a results folder (run.json, images, summary)");
  run->add_option("--scene", options.scene, "A built-in scene (clusterlab scenes) or a .gltf/.glb file")
      ->capture_default_str();
  run->add_option("--triangles", options.triangles, "Triangle budget of a built-in scene")
      ->capture_default_str()
      ->check(CLI::Range(2u, 100000000u));
  run->add_option("--method", text.methods, "Comma-separated methods: " + listedMethodNames())->capture_default_str();
  run->add_option("--min-size", options.cluster.minSize, "clusterlib minClusterSize")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  run->add_option("--max-size", options.cluster.maxSize, "Triangles per cluster at most (all methods)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  run->add_option("--underfill", options.cluster.underfill, "clusterlib costUnderfill")
      ->capture_default_str()
      ->check(CLI::Range(0.0f, 1000.0f));
  run->add_option("--overlap", options.cluster.overlap, "clusterlib costOverlap")
      ->capture_default_str()
      ->check(CLI::Range(0.0f, 1000.0f));
  run->add_option("--presplit", options.cluster.presplit, "clusterlib preSplitThreshold (0: off)")
      ->capture_default_str();
  run->add_option("--max-vertices", options.cluster.maxVertices,
                  "Unique vertices per cluster at most (0: no limit; clusterlib, meshopt)")
      ->capture_default_str();
  run->add_option("--underfill-vertices", options.cluster.underfillVertices, "clusterlib costUnderfillVertices")
      ->capture_default_str();
  std::string adjacencyList;
  for(const std::string& name : adjacencyNames())
    adjacencyList += (adjacencyList.empty() ? "" : ", ") + name;
  run->add_option("--adjacency", text.adjacency, "clusterlib connection weights: " + adjacencyList)
      ->capture_default_str()
      ->check(CLI::IsMember(adjacencyNames()));
  run->add_option("--clusters", options.clustersFile, "Evaluate this .clu clustering instead of making one")
      ->check(CLI::ExistingFile);
  run->add_option("--export-clusters", options.exportClusters, "Write METHOD.clu for each method run into this folder");
  run->add_option("--width", options.trace.width, "Image width")->capture_default_str()->check(CLI::Range(1u, 16384u));
  run->add_option("--height", options.trace.height, "Image height")
      ->capture_default_str()
      ->check(CLI::Range(1u, 16384u));
  run->add_option("--views", options.views,
                  "Automatic views: 1 oblique, 2 + front, 3 + top (glTF cameras when the file has them)")
      ->capture_default_str()
      ->check(CLI::Range(1u, 3u));
  run->add_option("--ao-samples", options.trace.aoSamples, "Ambient-occlusion rays per primary hit")
      ->capture_default_str()
      ->check(CLI::Range(0u, 1024u));
  run->add_option("--ao-distance", options.trace.aoDistance, "AO ray length, as a fraction of the scene's diagonal")
      ->capture_default_str()
      ->check(CLI::Range(0.0f, 10.0f));
  run->add_flag("--packets", options.trace.packets,
                "Trace flat and two-level in packets of 4 rays (visit counts stay single rays)");
  run->add_option("--threads", options.trace.threads, "Threads for clustering, builds and tracing (0: all)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  run->add_option("--out", options.out, "Results folder (default: results/runs/SCENE-TIME)");
  run->add_flag("!--no-images", options.images, "Skip the images");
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

  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e);
  }

  if(app.got_subcommand("scenes"))
  {
    for(const BuiltinScene& s : builtinScenes())
      std::printf("%-10s %s\n", s.name, s.description);
    return 0;
  }

  try
  {
    options.methods.clear();
    std::stringstream list(text.methods);
    for(std::string m; std::getline(list, m, ',');)
      options.methods.push_back(m);
    options.cluster.adjacency = *parseAdjacency(text.adjacency);  // IsMember checked the name
    for(int i = 0; i < argc; ++i)
      options.commandLine += (i ? " " : "") + std::string(argv[i]);
    const std::string folder = runClusterlab(options);
    std::printf("results: %s\n", folder.c_str());
    return 0;
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "clusterlab: %s\n", e.what());
    return 1;
  }
}
