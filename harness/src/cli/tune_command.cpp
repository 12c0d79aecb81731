#include "cli/tune_command.hpp"

#include "cli/terminal.hpp"
#include "trace/views.hpp"
#include "tune/tune.hpp"

#include <iostream>
#include <optional>
#include <sstream>

namespace clusterlab {

struct TuneCommand::Text
{
  tune::TuneOptions        options;
  std::string              adjacency;
  std::vector<std::string> cameras;
  std::string              out;
};

namespace {

// " (LO to HI)" for an option's help.
template <class T> std::string range(T lo, T hi)
{
  std::ostringstream text;
  text << " (" << lo << " to " << hi << ")";
  return text.str();
}

std::string adjacencyList()
{
  std::string list;
  for(const std::string& name : adjacencyNames())
    list += (list.empty() ? "" : ", ") + name;
  return list;
}

// The run options a tune shares with `clusterlab run`: the sizes and knobs
// of the default config, the image and rays of every point, Embree.
void addRunOptions(CLI::App& c, RunOptions& o, std::string& adjacency, std::vector<std::string>& cameras)
{
  using namespace limits;
  c.add_option("--triangles", o.triangles, "Triangle budget of a built-in scene" + range(kMinTriangles, kMaxTriangles))
      ->capture_default_str();
  c.add_option("--min-size", o.cluster.minSize, "minClusterSize of every point (at least 1)")->capture_default_str();
  c.add_option("--max-size", o.cluster.maxSize, "maxClusterSize of every point, the start with --tune-sizes")
      ->capture_default_str();
  c.add_option("--presplit", o.cluster.presplit, "preSplitThreshold (0: off)")->capture_default_str();
  c.add_option("--max-vertices", o.cluster.maxVertices, "Unique vertices per cluster at most (0: no limit)")
      ->capture_default_str();
  c.add_option("--underfill-vertices", o.cluster.underfillVertices,
               "costUnderfillVertices" + range(0.0f, kMaxCostWeight))
      ->capture_default_str();
  c.add_option("--adjacency", adjacency, "Connection weights: " + adjacencyList())->capture_default_str();
  c.add_option("--width", o.trace.width, "Image width" + range(1u, kMaxImageSide))->capture_default_str();
  c.add_option("--height", o.trace.height, "Image height" + range(1u, kMaxImageSide))->capture_default_str();
  c.add_option("--views", o.views,
               "Automatic views" + range(1u, kMaxViews) +
                   ": 1 oblique, 2 + front, 3 + top; without it a glTF file's own cameras are used when it has any")
      ->capture_default_str();
  c.add_option("--camera", cameras,
               "A view to trace instead, as run.json records it: ex,ey,ez,tx,ty,tz,ux,uy,uz,fovy_deg; repeatable");
  c.add_option("--ao-samples", o.trace.aoSamples, "AO rays per primary hit" + range(0u, kMaxAoSamples))
      ->capture_default_str();
  c.add_option("--ao-distance", o.trace.aoDistance,
               "AO ray length, fraction of the diagonal" + range(0.0f, kMaxAoDistance))
      ->capture_default_str();
  c.add_option("--packets", o.trace.packets, "Rays traced together: 1, 4, 8 or 16 (changes only the timing)")
      ->capture_default_str();
  c.add_option("--threads", o.trace.threads, "Threads, 0: all" + range(0, kMaxThreads))->capture_default_str();
  c.add_option("--embree-config", o.embreeConfig, "Appended to Embree's device configuration, e.g. isa=sse4.2");
  c.add_flag("--ignore-memory-estimate", o.ignoreMemoryEstimate, "Run even when the estimate exceeds the memory");
}

}  // namespace

TuneCommand::TuneCommand(CLI::App& app)
    : command_(app.add_subcommand(
          "tune", "Find the best costUnderfill and costOverlap (and sizes) for one or several scenes: a coarse grid, "
                  "then refinement around the best point; writes points.jsonl, tune.json, summary.txt, pictures")),
      text_(std::make_shared<Text>())
{
  tune::TuneOptions& o = text_->options;
  // Modest images: a tune measures tens of points.
  o.run.trace.width     = 320;
  o.run.trace.height    = 240;
  o.run.trace.aoSamples = 4;
  text_->adjacency      = adjacencyName(o.run.cluster.adjacency);
  command_
      ->add_option("--scene", o.scenes,
                   "Built-in scenes or .gltf/.glb files, comma-separated or repeated; "
                   "several: the geometric mean of each scene's ratio to the default")
      ->delimiter(',')
      ->capture_default_str();
  command_
      ->add_option("--objective", o.objective,
                   "The deterministic metric to minimise: " + tune::objectiveNames() +
                       ". The default, the exact pierced count, is the same on every CPU; visits_per_* are "
                       "Embree's visits, which change with its ISA (4- or 8-wide BVHs)")
      ->capture_default_str();
  command_->add_option("--budget", o.budget, "Points at most, the default config included" + range(1, 10000))
      ->capture_default_str();
  command_
      ->add_option("--max-clusters-ratio", o.maxClustersRatio,
                   "Points with more than R times the default config's clusters on a scene are not eligible "
                   "(0: no bound)")
      ->capture_default_str();
  command_->add_flag("--tune-sizes", o.tuneSizes,
                     "Also tune max_size (coarse: half, given, twice; min_size keeps its ratio to it). The objectives "
                     "count cluster boxes only, so smaller clusters look better: bound with --max-clusters-ratio");
  addRunOptions(*command_, o.run, text_->adjacency, text_->cameras);
  command_->add_option("--out", text_->out,
                       "Results folder (default: results/runs/tune-SCENE-TIME); if it exists, empty or a previous "
                       "results folder, which is replaced");
  command_->add_flag("!--no-images", o.pictures, "Skip the pictures (plot_sweep.py)");
}

int TuneCommand::runIfChosen(int argc, char** argv) const
{
  if(!command_->parsed())
    return -1;
  return exitCodeOf([&] {
    tune::TuneOptions options  = text_->options;
    options.run.trianglesGiven = command_->count("--triangles") > 0;
    options.run.viewsGiven     = command_->count("--views") > 0;
    for(const std::string& camera : text_->cameras)
      options.run.cameras.push_back(parseCamera(camera));
    const std::optional<Adjacency> adjacency = parseAdjacency(text_->adjacency);
    if(!adjacency)
      throw std::runtime_error("unknown --adjacency '" + text_->adjacency + "' (" + adjacencyList() + ")");
    options.run.cluster.adjacency = *adjacency;
    options.run.commandLine       = joinedCommandLine(argc, argv);
    return tune::runTune(options, text_->out, std::cout, std::cerr);
  });
}

}  // namespace clusterlab
