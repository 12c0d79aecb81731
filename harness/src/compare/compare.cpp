#include "compare/compare.hpp"

#include "compare/compare_metrics.hpp"
#include "compare/compare_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>

namespace clusterlab {
namespace {

void writeFile(const std::string& path, const std::string& text)
{
  std::ofstream file(path);
  file << text;
  if(!file.flush())
    throw std::runtime_error(path + ": cannot be written");
}

// Throws for input that cannot be compared: mixed schema versions, no match.
void checkUsable(const PointSet& base, const PointSet& fresh, const Comparison& result)
{
  std::vector<int> versions = base.schemaVersions;
  versions.insert(versions.end(), fresh.schemaVersions.begin(), fresh.schemaVersions.end());
  if(std::adjacent_find(versions.begin(), versions.end(), std::not_equal_to<>()) != versions.end())
    throw std::runtime_error("BASE and NEW mix schema versions; compare results of one schema");
  if(result.matched == 0)
    throw std::runtime_error("no point of BASE matches one of NEW (scene, method and config unless --ignore-config)");
}

}  // namespace

int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err)
{
  try
  {
    const std::map<std::string, double> tolerances = gatedBy(tolerancesWith(options.tolerances), options.gate);
    const PointSet                      base       = loadPoints(options.base);
    const PointSet                      fresh      = loadPoints(options.fresh);
    const Comparison                    result     = compareSets(base, fresh, tolerances, !options.ignoreConfig);
    checkUsable(base, fresh, result);
    out << compareText(result, options.base, options.fresh);
    // Only where asked: NEW may be a complete results folder, which a
    // comparison must not change.
    if(!options.jsonFile.empty())
      writeFile(options.jsonFile, compareJson(result, options.base, options.fresh, tolerances));
    if(!options.markdownFile.empty())
      writeFile(options.markdownFile, compareMarkdown(result, options.base, options.fresh));
    return result.regressed() ? 1 : 0;
  }
  catch(const std::exception& e)
  {
    err << "clusterlab compare: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace clusterlab
