#include "compare/compare.hpp"

#include "base/checked_write.hpp"
#include "compare/compare_metrics.hpp"
#include "compare/compare_report.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace clusterlab {
namespace {

// Throws for input that cannot be compared: mixed schema versions, no match.
void checkUsable(const PointSet& base, const PointSet& fresh, const Comparison& result)
{
  std::vector<int> versions = base.schemaVersions;
  versions.insert(versions.end(), fresh.schemaVersions.begin(), fresh.schemaVersions.end());
  for(const int version : versions)
    if(version != kResultsSchemaVersion)
      throw std::runtime_error("schema version " + std::to_string(version) + " is not one this clusterlab reads (" +
                               std::to_string(kResultsSchemaVersion) + ")");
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
    Comparison                          result     = compareSets(base, fresh, tolerances, !options.ignoreConfig);
    result.missingAllowed                          = options.allowMissing;
    checkUsable(base, fresh, result);
    out << compareText(result, options.base, options.fresh);
    // Only where asked: NEW may be a complete results folder, which a
    // comparison must not change.
    if(!options.jsonFile.empty())
      replaceFileChecked(options.jsonFile, compareJson(result, options.base, options.fresh, tolerances));
    if(!options.markdownFile.empty())
      replaceFileChecked(options.markdownFile, compareMarkdown(result, options.base, options.fresh));
    if(result.missingFails())  // the table is on `out`; the reason goes where errors go, too
      err << "clusterlab compare: " << result.onlyInBase.size()
          << " point(s) of BASE missing in NEW (the first: " << result.onlyInBase.front()
          << "); --allow-missing if a subset is meant\n";
    return result.failed() ? 1 : 0;
  }
  catch(const std::exception& e)
  {
    err << "clusterlab compare: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace clusterlab
