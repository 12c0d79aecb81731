#include "report/replay.hpp"

#include "base/json_file.hpp"
#include "cluster/clusterlib_input.hpp"
#include "trace/views.hpp"

#include <stdexcept>

namespace clusterlab {
namespace {

using nlohmann::json;

// Reads what a replay needs from one run.json, each failure a one-line
// reason naming the file and the field.
class RecordReader
{
public:
  explicit RecordReader(const std::string& path) : m_path(path), m_run(readJsonObject(path))
  {
    if(m_run.value("tool", "") != "clusterlab" || !m_run.contains("schema_version"))
      throw std::runtime_error(path + ": not a clusterlab run.json");
  }

  const json& run() const { return m_run; }

  // The object at `key` of `parent` (named `where` in messages).
  const json& object(const json& parent, const char* key, const std::string& where) const
  {
    if(!parent.contains(key) || !parent[key].is_object())
      throw missing(where + key);
    return parent[key];
  }
  const json& array(const json& parent, const char* key, const std::string& where) const
  {
    if(!parent.contains(key) || !parent[key].is_array())
      throw missing(where + key);
    return parent[key];
  }
  template <class T> T number(const json& parent, const char* key, const std::string& where) const
  {
    if(!parent.contains(key) || !parent[key].is_number())
      throw missing(where + key);
    return parent[key].get<T>();
  }
  std::string text(const json& parent, const char* key, const std::string& where) const
  {
    if(!parent.contains(key) || !parent[key].is_string())
      throw missing(where + key);
    return parent[key].get<std::string>();
  }
  std::runtime_error missing(const std::string& field) const
  {
    return std::runtime_error(m_path + ": no usable " + field + " to replay (run.json records it since cameras were" +
                              " added; rerun that version's command line instead)");
  }
  std::runtime_error bad(const std::string& what) const { return std::runtime_error(m_path + ": " + what); }

private:
  std::string m_path;
  json        m_run;
};

// The knobs every method of the run shared: clusterlib's config has all of
// them; without clusterlib, a size baseline's max_size (meshopt's config
// records the sizes meshoptimizer was given, which it reproduces too).
void readClusterSettings(const RecordReader& r, const json& methods, RunOptions& o)
{
  const json* best = nullptr;
  for(const char* name : {"clusterlib", "index", "morton", "random", "meshopt"})
    for(const json& m : methods)
      if(!best && m.value("method", "") == name)
        best = &m;
  if(!best)
    return;
  const json&      config = r.object(*best, "config", "methods[].");
  ClusterSettings& c      = o.cluster;
  c.maxSize               = r.number<uint32_t>(config, "max_size", "config.");
  if(config.contains("max_vertices"))
    c.maxVertices = r.number<uint32_t>(config, "max_vertices", "config.");
  if(best->value("method", "") != "clusterlib")
    return;
  c.minSize                   = r.number<uint32_t>(config, "min_size", "config.");
  c.underfill                 = float(r.number<double>(config, "cost_underfill", "config."));
  c.overlap                   = float(r.number<double>(config, "cost_overlap", "config."));
  c.presplit                  = r.number<uint32_t>(config, "presplit_threshold", "config.");
  c.underfillVertices         = float(r.number<double>(config, "cost_underfill_vertices", "config."));
  const std::string adjacency = r.text(config, "adjacency", "config.");
  const auto        parsed    = parseAdjacency(adjacency);
  if(!parsed)
    throw r.bad("unknown adjacency '" + adjacency + "'");
  c.adjacency = *parsed;
}

}  // namespace

RunOptions replayOptions(const std::string& path)
{
  const RecordReader r(path);
  const json&        run = r.run();
  RunOptions         o;

  const json&       scene  = r.object(run, "scene", "");
  const std::string source = r.text(scene, "source", "scene.");
  if(source == "built-in")
  {
    o.scene = r.text(scene, "name", "scene.");
    if(!scene.contains("triangle_budget") || !scene["triangle_budget"].is_number_unsigned())
      throw r.missing("scene.triangle_budget");
    o.triangles = scene["triangle_budget"].get<uint32_t>();
  }
  else
    o.scene = source;

  const json& methods = r.array(run, "methods", "");
  o.methods.clear();
  for(const json& m : methods)
  {
    const std::string name = r.text(m, "method", "methods[].");
    if(m.contains("source"))
      o.clustersFile = r.text(m, "source", "methods[].");  // measured a .clu file
    else
      o.methods.push_back(name);
  }
  readClusterSettings(r, methods, o);

  const json& settings = r.object(run, "settings", "");
  o.trace.width        = r.number<uint32_t>(settings, "width", "settings.");
  o.trace.height       = r.number<uint32_t>(settings, "height", "settings.");
  o.trace.aoSamples    = r.number<uint32_t>(settings, "ao_samples", "settings.");
  o.trace.aoDistance   = float(r.number<double>(settings, "ao_distance", "settings."));
  o.trace.packets      = r.number<uint32_t>(settings, "packets", "settings.");
  o.embreeConfig       = r.text(settings, "embree_config", "settings.");
  for(const json& camera : r.array(settings, "cameras", "settings."))
    o.cameras.push_back(parseCamera(r.text(camera, "camera", "settings.cameras[].")));
  if(o.cameras.empty())
    throw r.missing("settings.cameras");

  o.trace.threads = r.number<int>(r.object(run, "environment", ""), "threads", "environment.");
  o.images        = run.contains("images") && run["images"].is_object() && !run["images"].empty();
  return o;
}

}  // namespace clusterlab
