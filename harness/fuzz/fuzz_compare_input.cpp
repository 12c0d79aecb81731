// libFuzzer target: the bytes as compare's input, a sweep's points.jsonl and
// a run.json, each loaded (loadPoints) and compared with itself, by config
// and by scene and method alone (compareSets, which checks every gated
// metric's domain). Loading and comparing succeed or throw
// std::runtime_error with one line that starts with the file's path; a set
// compared with itself matches every point and regresses nothing.
#include "compare/compare_input.hpp"
#include "compare/compare_metrics.hpp"
#include "compare/comparison.hpp"
#include "fuzz_files.hpp"

#include <stdexcept>

namespace {

using namespace clusterlab;
using fuzz::require;
using fuzz::requireClearLineMessage;

void loadAndCompare(const std::string& name, const uint8_t* data, size_t size)
{
  const std::string path = fuzz::writeFuzzFile(name, data, size);
  try
  {
    const PointSet                      set        = loadPoints(path);
    const std::map<std::string, double> tolerances = tolerancesWith({});
    for(const bool withConfig : {true, false})
    {
      const Comparison result = compareSets(set, set, tolerances, withConfig);
      require(result.matched == set.points.size(), "a set compared with itself matches every point");
      require(result.onlyInBase.empty() && result.onlyInNew.empty(), "nothing is unmatched against itself");
      require(!result.failed(), "a set compared with itself does not fail");
    }
  }
  catch(const std::runtime_error& e)
  {
    requireClearLineMessage(e.what(), path, data, size);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  loadAndCompare("points.jsonl", data, size);
  loadAndCompare("run.json", data, size);
  return 0;
}
