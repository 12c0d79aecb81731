#include "sweep/sweep_grid.hpp"

#include "records/record_key.hpp"

#include "measure/options_check.hpp"
#include "report/run_report.hpp"
#include "scene/scene_lookup.hpp"
#include "trace/views.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <type_traits>

namespace clusterlab {
namespace {

using nlohmann::json;

// Calls `visit` with every combination of the lists' settings.
template <class Visit> void forEachSettings(const KnobLists& l, Visit&& visit)
{
  ClusterSettings s;
  for(uint32_t maxSize : l.maxSize)
    for(uint32_t minSize : l.minSize)
      for(float underfill : l.underfill)
        for(float overlap : l.overlap)
          for(uint32_t presplit : l.presplit)
            for(uint32_t maxVertices : l.maxVertices)
              for(float underfillVertices : l.underfillVertices)
                for(const std::string& adjacency : l.adjacency)
                {
                  const std::optional<Adjacency> a = parseAdjacency(adjacency);
                  if(!a)
                    throw std::runtime_error("unknown --adjacency '" + adjacency + "'");
                  s = {minSize, maxSize, underfill, overlap, presplit, maxVertices, underfillVertices, *a};
                  visit(s);
                }
}

}  // namespace

uint64_t gridPointBound(const KnobLists& l)
{
  uint64_t product = 1;
  for(const size_t n : {l.methods.size(), l.maxSize.size(), l.minSize.size(), l.underfill.size(), l.overlap.size(),
                        l.presplit.size(), l.maxVertices.size(), l.underfillVertices.size(), l.adjacency.size()})
    product = n != 0 && product > UINT64_MAX / n ? UINT64_MAX : product * n;
  const uint64_t perScene = product > UINT64_MAX - l.clusters.size() ? UINT64_MAX : product + l.clusters.size();
  return l.scenes.size() != 0 && perScene > UINT64_MAX / l.scenes.size() ? UINT64_MAX : perScene * l.scenes.size();
}

std::vector<SweepPoint> expandGrid(const KnobLists& lists, uint64_t maxPoints, const std::string& origin)
{
  if(const uint64_t bound = gridPointBound(lists); bound > maxPoints)
    throw std::runtime_error(origin + " has up to " + (bound == UINT64_MAX ? "2^64" : std::to_string(bound)) +
                             " points, more than --max-points " + std::to_string(maxPoints) +
                             "; shorten the knob lists, or raise --max-points for a grid that is meant to be this "
                             "large (sharded over a cluster)");
  std::vector<SweepPoint> points;
  std::set<std::string>   keys, sceneNames;
  for(const std::string& scene : lists.scenes)
  {
    const std::string name = sceneNameOf(scene);
    if(!sceneNames.insert(name).second)  // one file twice, two files of one name, a built-in and a file
      throw std::runtime_error("--scene lists two scenes named '" + name +
                               "': results are keyed by the scene's name, so each must be measured once");
    for(const std::string& methodName : lists.methods)
    {
      const ClusteringMethod* method = findMethod(methodName);
      if(method == nullptr || method->readsClusters)
        throw std::runtime_error("unknown method '" + methodName + "' (" + listedMethodNames() + ")");
      forEachSettings(lists, [&](const ClusterSettings& settings) {
        const std::string key = keyOf(name, method->name, configJson(method->config(settings)));
        if(keys.insert(key).second)
          points.push_back({points.size(), scene, name, method, settings, key, {}});
      });
    }
    // A file's clustering has no knobs: one point, keyed as its record is.
    for(const HashedClusters& file : lists.clusters)
      points.push_back({points.size(),
                        scene,
                        name,
                        findMethod("file"),
                        ClusterSettings{},
                        keyOf(name, file.name, json{{"clusters_hash", file.hash}}),
                        {file.name, file.path}});
  }
  return points;
}

Shard parseShard(const std::string& text)
{
  const size_t slash  = text.find('/');
  const auto   number = [&](const std::string& part) {
    if(part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos)
      throw std::runtime_error("--shard must be I/N with 0 <= I < N (got '" + text + "')");
    return size_t(std::stoul(part));
  };
  if(slash == std::string::npos)
    throw std::runtime_error("--shard must be I/N with 0 <= I < N (got '" + text + "')");
  const Shard shard{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if(shard.count == 0 || shard.index >= shard.count)
    throw std::runtime_error("--shard must be I/N with 0 <= I < N (got '" + text + "')");
  return shard;
}

// --camera's cameras as run.json records them: a grid with other cameras is
// another grid.
static std::vector<std::string> cameraTexts(const std::vector<Camera>& cameras)
{
  std::vector<std::string> texts;
  for(const Camera& c : cameras)
    texts.push_back(cameraText(c));
  return texts;
}

static json clustersJson(const std::vector<HashedClusters>& clusters)
{
  json list = json::array();
  for(const HashedClusters& c : clusters)
    list.push_back({{"name", c.name}, {"path", c.path}, {"hash", c.hash}});
  return list;
}

json gridJson(const KnobLists& l, const RunOptions& o)
{
  return {{"scenes", l.scenes},
          {"methods", l.methods},
          {knob::kMaxSize.key, l.maxSize},
          {knob::kMinSize.key, l.minSize},
          {knob::kUnderfill.key, l.underfill},
          {knob::kOverlap.key, l.overlap},
          {knob::kPresplit.key, l.presplit},
          {knob::kMaxVertices.key, l.maxVertices},
          {knob::kUnderfillVertices.key, l.underfillVertices},
          {knob::kAdjacency.key, l.adjacency},
          {"clusters", clustersJson(l.clusters)},
          {"triangles", o.triangles},
          {"width", o.trace.width},
          {"height", o.trace.height},
          {"views", o.views},
          {"ao_samples", o.trace.aoSamples},
          {"ao_distance", o.trace.aoDistance},
          {"packets", o.trace.packets},
          {"cameras", cameraTexts(o.cameras)},
          {"views_given", o.viewsGiven},
          {"embree_config", o.embreeConfig}};
}

RunOptions pointOptions(const RunOptions& base, const SweepPoint& point)
{
  RunOptions options   = base;
  options.scene        = point.scene;
  options.methods      = {point.method->name};
  options.clusterFiles = {};
  if(point.method->readsClusters)
    options.methods = {}, options.clusterFiles = {point.file};
  options.cluster      = point.settings;
  options.methodsGiven = true;
  return options;
}

std::vector<std::string> validateGrid(const std::vector<SweepPoint>& points, const RunOptions& base)
{
  if(!base.exportClusters.empty())
    throw std::runtime_error("sweep takes no --export-clusters: its points would overwrite each other's METHOD.clu");
  if(points.empty())
    throw std::runtime_error("the grid has no point");
  std::vector<std::string> warnings;  // each once, however many points give it
  for(const SweepPoint& point : points)
  {
    try
    {
      for(std::string& w : validateOptions(pointOptions(base, point)).warnings)
        if(std::find(warnings.begin(), warnings.end(), w) == warnings.end())
          warnings.push_back(std::move(w));
    }
    catch(const std::runtime_error& e)
    {
      throw std::runtime_error("grid point " + std::to_string(point.index) + " (" + point.key + "): " + e.what());
    }
  }
  return warnings;
}

}  // namespace clusterlab
