// clusterlab: measure what clusterings cost a ray tracer. The command line
// only: it fills RunOptions; measure/options_check.cpp checks them and
// run/run.cpp runs.
#include "base/build_features.hpp"
#include "base/metric_catalogue.hpp"
#include "build_identity.hpp"
#include "cli/compare_command.hpp"
#include "cli/run_command.hpp"
#include "cli/sweep_command.hpp"
#include "cli/terminal.hpp"
#include "cli/tune_command.hpp"
#include "run/run.hpp"
#include "scene/mesh.hpp"
#include "sweep/calibrate.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

int main(int argc, char** argv)
{
  using namespace clusterlab;
  CLI::App app{
      "clusterlab: groups triangles into clusters for ray tracing and measures, with Embree, what the clusters "
      "cost a ray tracer against no clustering (flat) and naive clusterings."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");
  // Taken when the binary was built (a generated header), as run.json records it.
  app.set_version_flag("--version", std::string("clusterlab ") + build::kVersion + ", commit " + build::kCommit +
                                        (build::kDirty ? " (tracked files modified)" : " (clean tree)") +
                                        (kImagesBuilt ? "" : ", without OpenImageIO (--no-images only)"));

  RunOptions options;
  RunText    text;
  CLI::App*  run =
      app.add_subcommand("run", "Cluster a scene, trace it, write a results folder (run.json, images, summary)");
  addRunOptions(*run, options, text, OptionSet::run);
  const SweepCommand sweep(app);
  const MergeCommand merge(app);
  app.add_subcommand("scenes", "List the built-in scenes");
  bool      metricsJson = false;
  CLI::App* metrics     = app.add_subcommand(
          "metrics", "List the metrics a run records: which way is better, how each is measured, what compare, sweep and "
                         "tune do with it");
  metrics->add_flag("--json", metricsJson, "The catalogue as JSON (the metrics.json of sweep and tune folders)");
  const CompareCommand     compare(app);
  const TuneCommand        tune(app);
  std::vector<std::string> calibrateFolders;
  CLI::App*                calibrateCommand = app.add_subcommand(
                     "calibrate", "Fit the traversal cost model's per-ray base and weights (non-negative) to the time ratios "
                                                 "of sweep or tune folders on this machine, and check it on each scene left out of the fit; the "
                                                 "model's fixed weights stay as they are");
  calibrateCommand->add_option("FOLDER", calibrateFolders, "Sweep or tune folders (their points.jsonl)")->required();

  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    // CLI11 prints the message (or the help); its own exit codes (105 to 114)
    // would read as crashes to a script, so a usage error is 2, as is usual.
    return app.exit(e) == 0 ? 0 : 2;
  }

  showProgressOnTerminal();
  if(const int code = compare.runIfChosen(); code >= 0)
    return code;
  if(const int code = sweep.runIfChosen(argc, argv); code >= 0)
    return code;
  if(const int code = merge.runIfChosen(argc, argv); code >= 0)
    return code;
  if(const int code = tune.runIfChosen(argc, argv); code >= 0)
    return code;
  if(app.got_subcommand("calibrate"))
  {
    try
    {
      std::fputs(calibrate(calibrateFolders).c_str(), stdout);
      return 0;
    }
    catch(const std::exception& e)
    {
      std::fprintf(stderr, "clusterlab: %s\n", e.what());
      return 1;
    }
  }
  if(app.got_subcommand("metrics"))
  {
    std::fputs(metricsJson ? metricCatalogueJson().c_str() : metricCatalogueTable().c_str(), stdout);
    return 0;
  }
  if(app.got_subcommand("scenes"))
  {
    for(const BuiltinScene& s : builtinScenes())
      std::printf("%-10s %s\n", s.name, s.description);
    return 0;
  }

  return exitCodeOf([&] {
    finishRunOptions(*run, options, text, argc, argv);
    return runClusterlab(options, std::cout, std::cerr);
  });
}
