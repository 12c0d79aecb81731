// clusterlab: measure what clusterings cost a ray tracer. The command line
// only: it fills RunOptions; run.cpp checks them (validateOptions) and runs.
#include "compare_command.hpp"
#include "interrupt.hpp"
#include "methods.hpp"
#include "run.hpp"
#include "run_command.hpp"
#include "sweep_command.hpp"
#include "tune_command.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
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

  RunOptions options;
  RunText    text;
  CLI::App*  run =
      app.add_subcommand("run", "Cluster a scene, trace it, write a results folder (run.json, images, summary)");
  addRunOptions(*run, options, text, KnobArity::single);
  const SweepCommand sweep(app);
  const MergeCommand merge(app);
  app.add_subcommand("scenes", "List the built-in scenes");
  const CompareCommand compare(app);
  const TuneCommand    tune(app);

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

  if(const int code = compare.runIfChosen(); code >= 0)
    return code;
  if(const int code = sweep.runIfChosen(argc, argv); code >= 0)
    return code;
  if(const int code = merge.runIfChosen(argc, argv); code >= 0)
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
    finishRunOptions(*run, options, text, argc, argv);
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
