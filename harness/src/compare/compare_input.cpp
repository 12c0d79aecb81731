#include "compare/compare_input.hpp"

#include "base/float_text.hpp"
#include "base/json_file.hpp"
#include "base/parallel_for.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void noteSchema(PointSet& set, const json& holder, const std::string& origin)
{
  const json* v = holder.contains("schema_version") ? &holder["schema_version"] : nullptr;
  // Range first, then the cast: get<int> would wrap 2^32 + 1 to 1.
  if(!v || !v->is_number_integer() || (v->is_number_unsigned() && v->get<uint64_t>() > 1000000) ||
     (!v->is_number_unsigned() && (v->get<int64_t>() < 0 || v->get<int64_t>() > 1000000)))
    throw std::runtime_error(origin + ": no schema_version that is a small integer");
  const int version = int(v->get<int64_t>());
  if(std::find(set.schemaVersions.begin(), set.schemaVersions.end(), version) == set.schemaVersions.end())
    set.schemaVersions.push_back(version);
}

ComparePoint pointFrom(json fields, const std::string& scene, const std::string& origin)
{
  if(!fields.is_object() || !fields.contains("method") || !fields["method"].is_string() || !fields.contains("config") ||
     !fields["config"].is_object())
    throw std::runtime_error(origin + ": a point without method or config");
  std::string method = fields["method"].get<std::string>();
  json        config = fields["config"];
  return {scene, std::move(method), std::move(config), std::move(fields), nullptr, origin};
}

// A run's triangle count and trace settings, which two matched points
// should share for their figures to be comparable.
json conditionsOf(const json& run)
{
  json conditions = run.contains("settings") ? run["settings"] : json::object();
  conditions.erase("embree_config");  // changes Embree's visits only
  // How the timing was repeated changes its summary, never a count.
  for(const char* timingOnly : {"repeats", "repeat_until", "max_repeats", "repeat_seconds"})
    conditions.erase(timingOnly);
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
  const std::string text = readOutsideFile(file, kMaxPointsFileBytes);
  // The lines that hold something, parsed in parallel (a 70,000-point sweep
  // is some 250 MB of JSON), then checked in file order so that the first
  // bad line is the one reported whatever the thread count.
  struct Line
  {
    size_t      start = 0, end = 0, number = 0;
    json        point;
    std::string error;
  };
  std::vector<Line> lines;
  size_t            number = 0;
  for(size_t start = 0; start < text.size();)
  {
    const size_t end = std::min(text.find('\n', start), text.size());
    ++number;
    const size_t content = text.find_first_not_of(" \t\r", start);
    if(content != std::string::npos && content < end)
      lines.push_back({start, end, number, {}, {}});
    start = end + 1;
  }
  const std::string name = file.string();
  parallelFor(lines.size(), [&](size_t k) {
    Line& line = lines[k];
    try
    {
      line.point =
          parseJsonText(text.substr(line.start, line.end - line.start), name + ":" + std::to_string(line.number));
    }
    catch(const std::exception& e)
    {
      line.error = e.what();
    }
  });
  set.points.reserve(set.points.size() + lines.size());
  for(Line& line : lines)
  {
    const std::string origin = name + ":" + std::to_string(line.number);
    if(!line.error.empty())
      throw std::runtime_error(line.error);
    json& point = line.point;
    if(point.is_discarded() || !point.is_object() || !point.contains("scene") || !point["scene"].is_string())
      throw std::runtime_error(origin + ": not a JSON object with a scene name");
    noteSchema(set, point, origin);
    json              conditions = point.contains("settings") ? conditionsOf(point) : json();
    const std::string scene      = point["scene"].get<std::string>();
    set.points.push_back(pointFrom(std::move(point), scene, origin));
    set.points.back().conditions = std::move(conditions);
  }
}

// Whether anything (a file, a FIFO, a dangling link) is at `path`.
bool present(const fs::path& path)
{
  std::error_code ec;
  return fs::exists(fs::symlink_status(path, ec));
}

// Adds the folder's own results; false when it has none. A run.json or
// points.jsonl that is there but no regular file is refused, not skipped.
bool addResultFolder(PointSet& set, const fs::path& folder)
{
  const bool run = present(folder / "run.json"), sweep = present(folder / "points.jsonl");
  if(run)
    addRunJson(set, folder / "run.json");
  if(sweep)
    addPointsJsonl(set, folder / "points.jsonl");
  return run || sweep;
}

void addPath(PointSet& set, const fs::path& path)
{
  std::error_code       ec;
  const fs::file_status status = fs::status(path, ec);
  if(ec && ec != std::errc::no_such_file_or_directory)
    throw std::runtime_error(path.string() + ": cannot be read (" + ec.message() + ")");
  if(!fs::is_directory(status))
  {
    if(!present(path))
      throw std::runtime_error(path.string() + ": no such file or folder");
    return path.extension() == ".jsonl" ? addPointsJsonl(set, path) : addRunJson(set, path);
  }
  if(addResultFolder(set, path))
    return;
  std::vector<fs::path> folders;
  for(const fs::directory_entry& entry : fs::directory_iterator(path, ec))
    if(entry.is_directory(ec))
      folders.push_back(entry.path());
  if(ec)
    throw std::runtime_error(path.string() + ": cannot be listed (" + ec.message() + ")");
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
