#include "sweep/sweep_folder.hpp"

#include "base/json_depth.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string shardText(const json& shard)
{
  return shard.value("index", json()).dump() + "/" + shard.value("count", json()).dump();
}

}  // namespace

json readSweepJson(const std::string& folder)
{
  const fs::path file = fs::path(folder) / "sweep.json";
  std::ifstream  in(file, std::ios::binary);
  if(!in)
    throw std::runtime_error(file.string() + ": missing or unreadable (not a sweep folder)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(jsonNestedDeeperThan(text, 64))
    throw std::runtime_error(file.string() + ": JSON nested too deep");
  const json sweep = json::parse(text, nullptr, false);
  if(sweep.is_discarded() || !sweep.is_object() || sweep.value("kind", "") != "sweep" || !sweep.contains("grid") ||
     !sweep.contains("shard") || !sweep["shard"].is_object())
    throw std::runtime_error(file.string() + ": not a clusterlab sweep's sweep.json");
  return sweep;
}

PointLines openSweepFolder(const std::string& folder, const json& grid, const json& shard, bool resume,
                           std::vector<std::string>& warnings)
{
  if(folder.empty())
    throw std::runtime_error("sweep needs --out DIR: the folder its points go to (and --resume continues)");
  std::error_code ec;
  if(fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw std::runtime_error("--out " + folder + ": exists and is not a folder");
  const bool empty = !fs::exists(folder, ec) || fs::is_empty(folder, ec);
  if(empty)
  {
    fs::create_directories(folder, ec);
    if(ec)
      throw std::runtime_error("--out " + folder + ": cannot create the folder: " + ec.message());
    return {};
  }
  if(!fs::exists(fs::path(folder) / "sweep.json"))
    throw std::runtime_error("--out " + folder + ": not empty and not a sweep folder; choose another");
  if(!resume)
    throw std::runtime_error("--out " + folder + " holds a sweep already: --resume continues it, or choose another");
  const json existing = readSweepJson(folder);
  if(existing["grid"] != grid)
    throw std::runtime_error("--resume: " + folder + " is a sweep of another grid (knobs or settings differ)");
  if(existing["shard"] != shard)
    throw std::runtime_error("--resume: " + folder + " is shard " + shardText(existing["shard"]) + ", not " +
                             shardText(shard));
  PointLines lines = readPointLines((fs::path(folder) / "points.jsonl").string(), LastLine::dropIfTruncated);
  if(lines.droppedLast)
    warnings.push_back(folder + "/points.jsonl: the last line was cut short; its point is measured again");
  return lines;
}

void writeSweepJson(const std::string& folder, const json& sweep)
{
  const fs::path file = fs::path(folder) / "sweep.json", temporary = fs::path(folder) / ".sweep.json.tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << sweep.dump(2) << "\n";
    if(!out)
      throw std::runtime_error(temporary.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(temporary, file, ec);
  if(ec)
    throw std::runtime_error(file.string() + ": cannot write: " + ec.message());
}

}  // namespace clusterlab
