// The options of `clusterlab run`, registered once for every subcommand that
// takes them: `run` binds each knob to one value, `sweep` to a list of
// values (comma-separated), so the two commands cannot drift apart.
#pragma once

#include "measure/stages.hpp"
#include "sweep/knob_lists.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace clusterlab {

// What the command line fills before it becomes RunOptions.
struct RunText
{
  std::string              methods = "clusterlib,morton,index";
  std::string              adjacency;
  KnobLists                lists;    // used when the options take lists
  std::vector<std::string> cameras;  // --camera, each as given
  std::string              replay;   // --replay's run.json (run only)
};

enum class KnobArity
{
  single,  // `run`: one value per knob
  list,    // `sweep`: a comma-separated list per knob
};

// Adds every option of `clusterlab run` to `command`. With KnobArity::list
// the knobs fill text.lists instead of options.
void addRunOptions(CLI::App& command, RunOptions& options, RunText& text, KnobArity arity);

// After parsing: the methods, the adjacency, the cameras, a --replay's
// options and the command line into `options`. Throws std::runtime_error with a one-line reason.
void finishRunOptions(const CLI::App& command, RunOptions& options, const RunText& text, int argc, char** argv);

// "none, edges, vertices", for help texts and errors.
std::string adjacencyList();

}  // namespace clusterlab
