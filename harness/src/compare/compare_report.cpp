#include "compare/compare_report.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace clusterlab {
namespace {

std::string number(const std::optional<double>& value)
{
  if(!value)
    return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", *value);
  return text;
}

std::string percent(const MetricChange& c)
{
  if(!c.base || !c.fresh)
    return c.fresh ? "new" : "missing";
  char text[32];
  std::snprintf(text, sizeof(text), "%+.2f%%", 100.0 * c.relative);
  return text;
}

const char* verdict(const MetricChange& c)
{
  return c.regressed ? "REGRESSED" : c.gated ? "ok (gated)" : "reported";
}

std::string summaryLine(const Comparison& r)
{
  size_t regressions = 0;
  for(const MetricChange& c : r.changes)
    regressions += c.regressed ? 1 : 0;
  return std::to_string(r.matched) + " point(s) matched, " + std::to_string(regressions) + " regression(s), " +
         std::to_string(r.onlyInBase.size()) + (r.missingAllowed ? " only in BASE (allowed), " : " missing in NEW, ") +
         std::to_string(r.onlyInNew.size()) + " only in NEW";
}

// How an unmatched BASE point is listed.
std::string missingLabel(const Comparison& r)
{
  return r.missingAllowed ? "only in BASE (allowed by --allow-missing)" : "missing in NEW";
}

std::string resultLine(const Comparison& r)
{
  if(r.regressed())
    return "regressed";
  if(r.missingFails())
    return "failed: " + std::to_string(r.onlyInBase.size()) +
           " point(s) of BASE missing in NEW (--allow-missing if a subset is meant)";
  return "no regression";
}

}  // namespace

namespace {

// Gated changes, one row each: the regressions first, then those within
// tolerance or better.
std::string gatedRows(const Comparison& result)
{
  std::string text;
  char        line[1024];
  for(const MetricChange& c : result.changes)
  {
    if(!c.gated)
      continue;
    if(text.empty())
    {
      std::snprintf(line, sizeof(line), "%-10s %-24s %12s %12s %12s %9s  %s\n", "verdict", "metric", "base", "new",
                    "change", "tolerance", "point");
      text += line;
    }
    std::snprintf(line, sizeof(line), "%-10s %-24s %12s %12s %12s %9s  %s\n", verdict(c), c.metric.c_str(),
                  number(c.base).c_str(), number(c.fresh).c_str(), percent(c).c_str(), number(c.tolerance).c_str(),
                  c.point.c_str());
    text += line;
  }
  return text;
}

// Reported changes (timing, Embree's visits, cluster count), one line per
// point: they never fail, so they are kept short.
std::string reportedLines(const Comparison& result)
{
  std::string text, point;
  for(const MetricChange& c : result.changes)
  {
    if(c.gated)
      continue;
    if(c.point != point)
    {
      if(!point.empty())
        text.append(1, '\n');
      text.append("reported   ").append(c.point).append(1, ':');
    }
    point = c.point;
    text.append(1, ' ').append(c.metric).append(1, ' ').append(percent(c));
    if(c.baseRange && c.freshRange)  // both repeated: the ranges tell a change from noise
    {
      char ranges[128];
      std::snprintf(ranges, sizeof(ranges), " (%.4g-%.4g -> %.4g-%.4g)", c.baseRange->first, c.baseRange->second,
                    c.freshRange->first, c.freshRange->second);
      text += ranges;
    }
  }
  return text.empty() ? text : text + "\n";
}

}  // namespace

std::string compareText(const Comparison& result, const std::string& base, const std::string& fresh)
{
  std::string text = "clusterlab compare " + base + " " + fresh + "\n" + summaryLine(result) + "\n";
  text += gatedRows(result) + reportedLines(result);
  for(const std::string& note : result.notes)
    text += "note: " + note + "\n";
  for(const std::string& key : result.onlyInBase)
    text += missingLabel(result) + ": " + key + "\n";
  for(const std::string& key : result.onlyInNew)
    text += "only in NEW: " + key + "\n";
  return text + "RESULT: " + resultLine(result) + "\n";
}

// A path for a document others read: relative to the working folder, and
// never the machine's absolute layout (the last two parts when it lies
// elsewhere).
std::string shownPath(const std::string& path)
{
  namespace fs = std::filesystem;
  const fs::path given(path);
  if(!given.is_absolute())
    return path;
  std::error_code ec;
  const fs::path  relative = given.lexically_relative(fs::current_path(ec));
  if(!ec && !relative.empty() && *relative.begin() != "..")
    return relative.string();
  const fs::path parent = given.parent_path().filename();
  return (parent.empty() ? given.filename() : parent / given.filename()).string();
}

std::string compareMarkdown(const Comparison& result, const std::string& baseGiven, const std::string& freshGiven)
{
  const std::string base = shownPath(baseGiven), fresh = shownPath(freshGiven);
  std::string md = "# clusterlab compare\n\n`" + base + "` against `" + fresh + "`: " + summaryLine(result) + ".\n\n" +
                   (result.regressed()      ? "**Regressed.**\n\n"
                    : result.missingFails() ? "**Failed: points of BASE are missing in NEW.**\n\n"
                                            : "**No regression.**\n\n");
  if(!result.changes.empty())
    md += "| verdict | metric | base | new | change | tolerance | point |\n|---|---|---|---|---|---|---|\n";
  for(const MetricChange& c : result.changes)
    md += "| " + std::string(verdict(c)) + " | " + c.metric + " | " + number(c.base) + " | " + number(c.fresh) + " | " +
          percent(c) + " | " + (c.gated ? number(c.tolerance) : "-") + " | `" + c.point + "` |\n";
  for(const std::string& note : result.notes)
    md += "\nNote: `" + note + "`\n";
  if(!result.onlyInBase.empty() || !result.onlyInNew.empty())
    md += "\n## Unmatched points\n\n";
  for(const std::string& key : result.onlyInBase)
    md += "- " + missingLabel(result) + ": `" + key + "`\n";
  for(const std::string& key : result.onlyInNew)
    md += "- only in NEW: `" + key + "`\n";
  return md;
}

std::string compareJson(const Comparison& result, const std::string& base, const std::string& fresh,
                        const std::map<std::string, double>& tolerances)
{
  using nlohmann::json;
  json changes = json::array();
  for(const MetricChange& c : result.changes)
  {
    json entry{{"point", c.point}, {"metric", c.metric}, {"gated", c.gated},          {"regressed", c.regressed},
               {"base", nullptr},  {"new", nullptr},     {"relative_change", nullptr}};
    if(c.base)
      entry["base"] = *c.base;
    if(c.fresh)
      entry["new"] = *c.fresh;
    if(c.base && c.fresh && std::isfinite(c.relative))
      entry["relative_change"] = c.relative;
    if(c.gated)
      entry["tolerance"] = c.tolerance;
    if(c.baseRange)
      entry["base_range"] = {c.baseRange->first, c.baseRange->second};
    if(c.freshRange)
      entry["new_range"] = {c.freshRange->first, c.freshRange->second};
    changes.push_back(entry);
  }
  const json out{{"schema_version", 1},
                 {"base", base},
                 {"new", fresh},
                 {"matched", result.matched},
                 {"regressed", result.regressed()},
                 {"failed", result.failed()},
                 {"missing_allowed", result.missingAllowed},
                 {"tolerances", tolerances},
                 {"changes", changes},
                 {"only_in_base", result.onlyInBase},
                 {"only_in_new", result.onlyInNew},
                 {"notes", result.notes}};
  return out.dump(2) + "\n";
}

}  // namespace clusterlab
