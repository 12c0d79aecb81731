#include "records/sweep_folder.hpp"

#include "base/checked_write.hpp"
#include "base/json_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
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
  const fs::path  file = fs::path(folder) / "sweep.json";
  std::error_code ec;
  if(!fs::exists(fs::symlink_status(file, ec)))
    throw std::runtime_error(file.string() + ": missing (not a sweep folder)");
  const json sweep  = readJsonObject(file.string());
  const auto isText = [&](const char* key) { return sweep.contains(key) && sweep[key].is_string(); };
  if(!isText("kind") || sweep["kind"] != "sweep" || !sweep.contains("grid") || !sweep["grid"].is_object() ||
     !sweep.contains("shard") || !sweep["shard"].is_object())
    throw std::runtime_error(file.string() + ": not a clusterlab sweep's sweep.json");
  return sweep;
}

PointLines openSweepFolder(const std::string& folder, const json& grid, const json& shard, bool resume,
                           FolderLock& lock, std::vector<std::string>& warnings)
{
  if(folder.empty())
    throw std::runtime_error("sweep needs --out DIR: the folder its points go to (and --resume continues)");
  std::error_code ec;
  if(fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw std::runtime_error("--out " + folder + ": exists and is not a folder");
  fs::create_directories(folder, ec);
  if(ec)
    throw std::runtime_error("--out " + folder + ": cannot create the folder: " + ec.message());
  lock = FolderLock(folder);  // before anything in it is read: the holder may be writing
  // A folder that holds no more than the lock and a sweep.json that was
  // never renamed into place (a sweep killed before its first point, or
  // refused after taking the lock) has nothing measured: it starts again.
  const fs::path temporary = fs::path(folder) / ".sweep.json.tmp";
  bool           empty     = true;
  for(const fs::directory_entry& entry : fs::directory_iterator(folder, ec))
    empty = empty && (entry.path().filename() == kLockFileName || entry.path() == temporary);
  if(empty)
  {
    fs::remove(temporary, ec);
    return {};
  }
  if(!fs::exists(fs::symlink_status(fs::path(folder) / "sweep.json", ec)))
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
  writeFileChecked(temporary, sweep.dump(2) + "\n");
  std::error_code ec;
  fs::rename(temporary, file, ec);
  if(ec)
    throw std::runtime_error(file.string() + ": cannot write: " + ec.message());
}

}  // namespace clusterlab
