#include "compare/compare_input.hpp"

#include "base/float_text.hpp"
#include "base/json_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void noteSchema(PointSet& set, const json& holder, const std::string& origin)
{
  if(!holder.contains("schema_version") || !holder["schema_version"].is_number_integer())
    throw std::runtime_error(origin + ": no integer schema_version");
  const int version = holder["schema_version"].get<int>();
  if(std::find(set.schemaVersions.begin(), set.schemaVersions.end(), version) == set.schemaVersions.end())
    set.schemaVersions.push_back(version);
}

ComparePoint pointFrom(const json& fields, const std::string& scene, const std::string& origin)
{
  if(!fields.is_object() || !fields.contains("method") || !fields["method"].is_string() || !fields.contains("config") ||
     !fields["config"].is_object())
    throw std::runtime_error(origin + ": a point without method or config");
  return {scene, fields["method"].get<std::string>(), fields["config"], fields, nullptr, origin};
}

// A run's triangle count and trace settings, which two matched points
// should share for their figures to be comparable.
json conditionsOf(const json& run)
{
  json conditions = run.contains("settings") ? run["settings"] : json::object();
  conditions.erase("embree_config");  // changes Embree's visits only
  conditions.erase("repeats");        // changes how timing is summarised, never a count
  if(conditions.contains("cameras") && conditions["cameras"].is_array())
    for(json& camera : conditions["cameras"])
      if(camera.is_object())
        camera.erase("hit_fraction");  // measured, not a condition of the measurement
  if(run.contains("scene") && run["scene"].is_object() && run["scene"].contains("triangles"))
    conditions["triangles"] = run["scene"]["triangles"];
  return conditions;
}

json parseFile(const fs::path& file)
{
  return readJsonObject(file.string());
}

void addRunJson(PointSet& set, const fs::path& file)
{
  const json run = parseFile(file);
  noteSchema(set, run, file.string());
  if(!run.contains("scene") || !run["scene"].contains("name") || !run["scene"]["name"].is_string() ||
     !run.contains("methods") || !run["methods"].is_array())
    throw std::runtime_error(file.string() + ": no scene name or methods");
  const std::string scene      = run["scene"]["name"].get<std::string>();
  const json        conditions = conditionsOf(run);
  for(const json& method : run["methods"])
  {
    set.points.push_back(pointFrom(method, scene, file.string()));
    set.points.back().conditions = conditions;
  }
}

void addPointsJsonl(PointSet& set, const fs::path& file)
{
  std::ifstream in(file);
  if(!in)
    throw std::runtime_error(file.string() + ": cannot be read");
  size_t number = 0;
  for(std::string line; std::getline(in, line);)
  {
    const std::string origin = file.string() + ":" + std::to_string(++number);
    if(line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    const json point = parseJsonText(line, origin);
    if(point.is_discarded() || !point.is_object() || !point.contains("scene") || !point["scene"].is_string())
      throw std::runtime_error(origin + ": not a JSON object with a scene name");
    noteSchema(set, point, origin);
    set.points.push_back(pointFrom(point, point["scene"].get<std::string>(), origin));
    if(point.contains("settings"))
      set.points.back().conditions = conditionsOf(point);
  }
}

// Adds the folder's own results; false when it has none.
bool addResultFolder(PointSet& set, const fs::path& folder)
{
  const bool run = fs::is_regular_file(folder / "run.json"), sweep = fs::is_regular_file(folder / "points.jsonl");
  if(run)
    addRunJson(set, folder / "run.json");
  if(sweep)
    addPointsJsonl(set, folder / "points.jsonl");
  return run || sweep;
}

void addPath(PointSet& set, const fs::path& path)
{
  if(fs::is_regular_file(path))
    return path.extension() == ".jsonl" ? addPointsJsonl(set, path) : addRunJson(set, path);
  if(!fs::is_directory(path))
    throw std::runtime_error(path.string() + ": no such file or folder");
  if(addResultFolder(set, path))
    return;
  std::vector<fs::path> folders;
  for(const fs::directory_entry& entry : fs::directory_iterator(path))
    if(entry.is_directory())
      folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());
  for(const fs::path& folder : folders)
    addResultFolder(set, folder);
}

}  // namespace

std::string ComparePoint::key(bool withConfig) const
{
  std::string key = scene;
  key.append(1, ' ').append(method);
  if(withConfig)
    key.append(1, ' ').append(configText(config));
  return key;
}

PointSet loadPoints(const std::string& path)
{
  PointSet set;
  addPath(set, path);
  return set;
}

}  // namespace clusterlab
