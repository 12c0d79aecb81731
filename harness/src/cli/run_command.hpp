// The options of `clusterlab run`, registered once for every subcommand that
// takes them: `run` binds each knob to one value, `sweep` to a list of
// values (comma-separated), `tune` takes the subset that describes its
// points' default config, image and rays (its own --scene, --out and
// pictures options stand for the rest); so the three cannot drift apart. The
// names are those of measure/run_arguments.hpp and cluster/knobs.hpp, which
// print options back.
#pragma once

#include "measure/run_options.hpp"
#include "records/knob_lists.hpp"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace clusterlab {

// What the command line fills before it becomes RunOptions.
struct RunText
{
  std::string              methods = "clusterlib,morton,index";
  std::string              adjacency;
  KnobLists                lists;     // used when the options take lists
  std::vector<std::string> cameras;   // --camera, each as given
  std::vector<std::string> clusters;  // --clusters, each as given
  std::string              replay;    // --replay's run.json (run only)
  std::string              pin;       // --pin's CPU list, as given
  std::string              up = "y";  // --up, as given
};

enum class OptionSet
{
  run,    // `run`: one value per knob
  sweep,  // `sweep`: a comma-separated list per knob
  tune,   // `tune`: one value per knob, without the scene, methods, the two costs it searches, and the outputs
};

// Adds the options of `clusterlab run` that `set` takes to `command`, with
// the values in `options` as their defaults. With OptionSet::sweep the knobs
// fill text.lists instead of options.
void addRunOptions(CLI::App& command, RunOptions& options, RunText& text, OptionSet set);

// After parsing: the methods, the adjacency, the cameras, a --replay's
// options and the command line into `options`. Throws std::runtime_error with a one-line reason.
void finishRunOptions(const CLI::App& command, RunOptions& options, const RunText& text, int argc, char** argv);

// " (LO to HI)": an option's accepted range (measure/run_options.hpp's
// limits), for its help text.
template <class T> std::string rangeText(T lo, T hi)
{
  std::ostringstream text;
  text << " (" << lo << " to " << hi << ")";
  return text.str();
}

// Refuses a negative value of an unsigned option before CLI11 converts it
// (its conversion to size_t or uint64_t takes "-1" as 2^64 - 1).
inline CLI::Validator notNegative()
{
  return CLI::Validator(
      [](std::string& value) {
        return value.find('-') == std::string::npos ? std::string() : "a count, not negative (got " + value + ")";
      },
      "", "NOT_NEGATIVE");
}

// Refuses what is not a count that fits in 64 bits before CLI11 converts
// it (which wraps 2^64 to 0, silently): digits only, no overflow.
inline CLI::Validator count64()
{
  return CLI::Validator(
      [](std::string& value) {
        uint64_t    parsed = 0;
        const char* end    = value.data() + value.size();
        const auto  result = std::from_chars(value.data(), end, parsed);
        if(!value.empty() && value[0] == '-')
          return "a count, not negative (got " + value + ")";
        if(value.empty() || result.ptr != end || result.ec == std::errc::invalid_argument)
          return "a count, digits only (got " + value + ")";
        if(result.ec == std::errc::result_out_of_range)
          return "a count of at most 18446744073709551615 (got " + value + ")";
        return std::string();
      },
      "", "COUNT64");
}

// "none, edges, vertices", for help texts and errors.
std::string adjacencyList();

}  // namespace clusterlab
