#include "sweep/merge.hpp"

#include "base/json_file.hpp"
#include "base/metric_catalogue.hpp"
#include "base/results_folder.hpp"
#include "records/sweep_folder.hpp"
#include "records/sweep_points.hpp"
#include "sweep/sweep_grid.hpp"
#include "sweep/sweep_summary.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ShardFolder
{
  std::string folder;
  json        sweep;
  size_t      index = 0, count = 0;
  PointLines  lines;
};

ShardFolder readShard(const std::string& folder)
{
  ShardFolder s{folder, readSweepJson(folder), 0, 0, {}};
  const json& shard = s.sweep["shard"];
  if(!shard.contains("index") || !shard["index"].is_number_unsigned() || !shard.contains("count") ||
     !shard["count"].is_number_unsigned() || shard["count"].get<size_t>() == 0 ||
     shard["index"].get<size_t>() >= shard["count"].get<size_t>())
    throw std::runtime_error(folder + "/sweep.json: a damaged shard entry");
  s.index = shard["index"].get<size_t>(), s.count = shard["count"].get<size_t>();
  // What the merged sweep.json copies from every shard.
  const auto has = [&](const char* key, bool (json::*kind)() const noexcept) {
    return s.sweep.contains(key) && (s.sweep[key].*kind)();
  };
  if(!has("command_line", &json::is_string) || !has("environment", &json::is_object))
    throw std::runtime_error(folder + "/sweep.json: no command_line or environment (the merged sweep.json records "
                                      "both for every shard)");
  for(const char* key : {"cpu", "embree_isa"})
    if(s.sweep["environment"].contains(key) && !s.sweep["environment"][key].is_string())
      throw std::runtime_error(folder + "/sweep.json: environment." + key + " is not a text");
  s.lines = readPointLines((fs::path(folder) / "points.jsonl").string(), LastLine::mustBeWhole);
  return s;
}

// The knob lists of a shard's grid; every failure names its sweep.json.
KnobLists gridLists(const ShardFolder& s)
{
  const std::string file = s.folder + "/sweep.json";
  try
  {
    return interpretJson(file, [&] { return listsFromGridJson(s.sweep["grid"]); });
  }
  catch(const std::runtime_error& e)
  {
    const std::string what = e.what();
    throw std::runtime_error(what.rfind(file, 0) == 0 ? what : file + ": " + what);
  }
}

std::string shardName(size_t index, size_t count)
{
  return std::to_string(index) + "/" + std::to_string(count);
}

// Every shard once, of one grid and one count.
void checkShardSet(const std::vector<ShardFolder>& shards)
{
  const ShardFolder&                   first = shards.front();
  std::map<size_t, const ShardFolder*> byIndex;
  for(const ShardFolder& s : shards)
  {
    if(s.sweep["grid"] != first.sweep["grid"])
      throw std::runtime_error(first.folder + " and " + s.folder + " are shards of different grids");
    if(s.count != first.count)
      throw std::runtime_error(first.folder + " is shard " + shardName(first.index, first.count) + " and " + s.folder +
                               " shard " + shardName(s.index, s.count) + ": different shard counts");
    if(const auto [it, added] = byIndex.emplace(s.index, &s); !added)
      throw std::runtime_error("shard " + shardName(s.index, s.count) + " is given twice: " + it->second->folder +
                               " and " + s.folder);
  }
  for(size_t i = 0; i < first.count; ++i)
    if(!byIndex.count(i))
      throw std::runtime_error("shard " + shardName(i, first.count) + " is missing");
}

// Where a shard was measured, as far as its figures may depend on it: the
// CPU, the ISA and version of Embree (its visits), and the commit of the
// clusterlab that measured it (a modified tree is another build).
std::string environmentKey(const ShardFolder& s)
{
  const json& e    = s.sweep["environment"];
  const auto  text = [&](const char* key, const char* otherwise) {
    return e.contains(key) && e[key].is_string() ? e[key].get<std::string>() : std::string(otherwise);
  };
  const bool dirty = e.contains("git_dirty") && e["git_dirty"].is_boolean() && e["git_dirty"].get<bool>();
  return text("cpu", "unknown CPU") + " " + text("embree_isa", "unknown ISA") + ", Embree " +
         text("embree_version", "unknown") + ", commit " + text("git_commit", "unknown").substr(0, 12) +
         (dirty ? " (modified)" : "");
}

// The records of every shard by key, each checked against its slice; each
// tagged with its shard's environment key when `tag` (shards measured in
// different environments, whose timings are correlated apart).
std::map<std::string, json> shardRecords(const std::vector<ShardFolder>& shards, const std::vector<SweepPoint>& grid,
                                         bool tag)
{
  std::map<std::string, size_t> indexOf;
  for(const SweepPoint& p : grid)
    indexOf[p.key] = p.index;
  std::map<std::string, json> records;
  for(const ShardFolder& s : shards)
  {
    size_t expected = 0;
    for(const SweepPoint& p : grid)
      expected += Shard{s.index, s.count}.holds(p.index) ? 1 : 0;
    for(const json& r : s.lines.records)
    {
      const std::string key = recordKey(r);
      const auto        it  = indexOf.find(key);
      if(it == indexOf.end() || !Shard{s.index, s.count}.holds(it->second) || records.count(key))
        throw std::runtime_error(s.folder +
                                 "/points.jsonl: a damaged record (not one of the shard's points, or "
                                 "twice: " +
                                 key + ")");
      records[key] = r;
      if(tag)
        records[key]["environment_key"] = environmentKey(s);
    }
    if(s.lines.records.size() != expected)
      throw std::runtime_error(s.folder + ": shard " + shardName(s.index, s.count) + " is incomplete (" +
                               std::to_string(s.lines.records.size()) + " of " + std::to_string(expected) +
                               " points); finish it with the same sweep command and --resume");
  }
  return records;
}

void checkOut(const std::string& out)
{
  if(out.empty())
    throw std::runtime_error("merge needs --out DIR");
  std::error_code ec;
  if(fs::exists(out, ec) && (!fs::is_directory(out, ec) || !fs::is_empty(out, ec)))
    throw std::runtime_error("--out " + out + ": exists and is not an empty folder");
}

}  // namespace

std::string mergeSweeps(const std::vector<std::string>& folders, const std::string& out, const std::string& commandLine,
                        std::ostream& text, uint64_t maxPoints)
{
  checkOut(out);
  if(folders.empty())
    throw std::runtime_error("merge needs at least one shard folder");
  std::vector<ShardFolder> shards;
  for(const std::string& folder : folders)
    shards.push_back(readShard(folder));
  checkShardSet(shards);
  const std::string             gridFile = shards.front().folder + "/sweep.json";
  const std::vector<SweepPoint> grid     = expandGrid(gridLists(shards.front()), maxPoints, gridFile);
  std::set<std::string>         environments;
  for(const ShardFolder& s : shards)
    environments.insert(environmentKey(s));
  const std::map<std::string, json> records = shardRecords(shards, grid, environments.size() > 1);

  std::vector<json> ordered;
  for(const SweepPoint& p : grid)
    ordered.push_back(records.at(p.key));
  json sweep            = shards.front().sweep;
  sweep["status"]       = "complete";
  sweep["command_line"] = commandLine;
  sweep["shard"]        = {{"index", 0}, {"count", 1}};
  sweep["shard_points"] = ordered.size();
  sweep["correlation"]  = correlationSummary(ordered);
  sweep["sheets"]       = json::array();
  json from             = json::array();
  for(const ShardFolder& s : shards)
    from.push_back({{"folder", s.folder},
                    {"shard", s.sweep["shard"]},
                    {"command_line", s.sweep["command_line"]},
                    {"environment", s.sweep["environment"]},
                    {"timings", s.sweep.value("timings", json())}});
  sweep["merged_from"] = from;
  if(environments.size() > 1)  // recorded, not only warned: the merged folder says it was pooled
    sweep["mixed_environments"] = std::vector<std::string>(environments.begin(), environments.end());
  sweep.erase("timings");

  // Written beside its place, renamed in when whole.
  fs::path destination = fs::absolute(out).lexically_normal();
  if(destination.filename().empty())  // "out/"
    destination = destination.parent_path();
  fs::create_directories(destination.parent_path());
  const fs::path temporary = makeSiblingFolder(destination, "merge");
  try
  {
    PointWriter writer((temporary / "points.jsonl").string(), 0);
    for(const json& r : ordered)
      writer.append(r.dump());
    writePointsCsv((temporary / "points.csv").string(), ordered);
    writeSweepJson(temporary.string(), sweep);
    writeMetricCatalogue(temporary.string());
    std::error_code ec;
    fs::remove(destination, ec);  // an empty folder, checked above
    fs::rename(temporary, destination);
  }
  catch(...)
  {
    std::error_code ec;
    fs::remove_all(temporary, ec);
    throw;
  }
  if(environments.size() > 1)
  {
    std::string list;
    for(const std::string& e : environments)
      list += (list.empty() ? "" : "; ") + e;
    text << "merge: warning: the shards were measured in " << environments.size() << " environments (" << list
         << "): their timings, and Embree's visits across ISAs or versions, are not comparable, so the correlations "
            "are computed per environment, each point records its environment_key and sweep.json lists them as "
            "mixed_environments\n";
  }
  text << "merge: " << shards.size() << " shards, " << ordered.size() << " points\n"
       << correlationTable(sweep["correlation"]);
  return destination.string();
}

}  // namespace clusterlab
