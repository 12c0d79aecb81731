#include "report/replay.hpp"

#include "base/json_file.hpp"
#include "cluster/clusterlib_input.hpp"
#include "cluster/methods.hpp"
#include "trace/views.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>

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
    if(!m_run.contains("tool") || m_run["tool"] != "clusterlab" || !m_run.contains("schema_version"))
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
  // The number at `key`, its range checked as a double before the cast:
  // a recorded width of 1e30 would wrap to 0, threads 1e30 to INT_MIN, a
  // budget of 2^32 + 2 to 2.
  template <class T> T number(const json& parent, const char* key, const std::string& where) const
  {
    if(!parent.contains(key) || !parent[key].is_number())
      throw missing(where + key);
    const double value = parent[key].get<double>();
    if constexpr(std::is_integral_v<T>)
    {
      if(!(value >= double(std::numeric_limits<T>::min()) && value <= double(std::numeric_limits<T>::max())) ||
         std::floor(value) != value)
        throw bad(where + key + " is " + parent[key].dump() + ", not an integer from " +
                  std::to_string(std::numeric_limits<T>::min()) + " to " +
                  std::to_string(std::numeric_limits<T>::max()));
    }
    else if(!std::isfinite(value) || std::fabs(value) > double(std::numeric_limits<float>::max()))
      throw bad(where + key + " is " + parent[key].dump() + ", not a finite number");
    return T(value);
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

// A recorded config as the method table's values: a count stays a count,
// any other number is a weight, a text a text.
std::vector<ConfigValue> configValues(const RecordReader& r, const json& config)
{
  std::vector<ConfigValue> values;
  for(auto it = config.begin(); it != config.end(); ++it)
  {
    const json& v = it.value();
    if(v.is_number_unsigned() && v.get<uint64_t>() <= UINT32_MAX)
      values.push_back({it.key(), v.get<uint32_t>()});
    else if(v.is_number())
    {
      if(!std::isfinite(v.get<double>()) || v.get<double>() < 0 ||
         v.get<double>() > double(std::numeric_limits<float>::max()))
        throw r.bad("config." + it.key() + " is " + v.dump() + ", not a count or weight (finite, >= 0)");
      values.push_back({it.key(), float(v.get<double>())});
    }
    else if(v.is_string())
      values.push_back({it.key(), v.get<std::string>()});
    else
      throw r.bad("config." + it.key() + " is neither a number nor a text");
  }
  return values;
}

// The knobs the run's methods shared, as the method table reads them back
// from their configs (settingsFromConfigs).
void readClusterSettings(const RecordReader& r, const json& methods, RunOptions& o)
{
  std::vector<const ClusteringMethod*>  known;
  std::vector<std::vector<ConfigValue>> configs;
  for(const json& m : methods)
    if(const ClusteringMethod* method = findMethod(r.text(m, "method", "methods[]."));
       method && !method->config({}).empty())
    {
      known.push_back(method);
      configs.push_back(configValues(r, r.object(m, "config", "methods[].")));
    }
  try
  {
    o.cluster = settingsFromConfigs(known, configs, o.cluster);
  }
  catch(const std::runtime_error& e)
  {
    throw r.bad(std::string(e.what()) + " to replay");
  }
}

RunOptions recordedOptions(const std::string& path)
{
  const RecordReader r(path);
  const json&        run = r.run();
  RunOptions         o;

  const json&       scene  = r.object(run, "scene", "");
  const std::string source = r.text(scene, "source", "scene.");
  if(source == "built-in")
  {
    o.scene     = r.text(scene, "name", "scene.");
    o.triangles = r.number<uint32_t>(scene, "triangle_budget", "scene.");
  }
  else
    o.scene = source;

  const json& methods = r.array(run, "methods", "");
  o.methods.clear();
  for(const json& m : methods)
  {
    const std::string name = r.text(m, "method", "methods[].");
    if(m.contains("source"))  // measured a .clu file, as the method `name` ("file" before names)
      o.clusterFiles.push_back({name, r.text(m, "source", "methods[].")});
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
  // Runs before the timing protocol timed once.
  o.repeats = settings.contains("repeats") ? r.number<uint32_t>(settings, "repeats", "settings.") : 1u;
  if(settings.contains("repeat_until"))  // runs before --repeat-until: exactly --repeat
  {
    o.repeatUntil   = r.number<double>(settings, "repeat_until", "settings.");
    o.maxRepeats    = r.number<uint32_t>(settings, "max_repeats", "settings.");
    o.repeatSeconds = r.number<double>(settings, "repeat_seconds", "settings.");
  }
  o.embreeConfig = r.text(settings, "embree_config", "settings.");
  if(settings.contains("up"))  // runs before --up: y
  {
    const std::optional<UpAxis> up = parseUpAxis(r.text(settings, "up", "settings."));
    if(!up)
      throw r.bad("settings.up is not x, y or z");
    o.up = *up;
  }
  for(const json& camera : r.array(settings, "cameras", "settings."))
    o.cameras.push_back(parseCamera(r.text(camera, "camera", "settings.cameras[].")));
  if(o.cameras.empty())
    throw r.missing("settings.cameras");

  o.trace.threads = r.number<int>(r.object(run, "environment", ""), "threads", "environment.");
  o.images        = run.contains("images") && run["images"].is_object() && !run["images"].empty();
  return o;
}

}  // namespace

RunOptions replayOptions(const std::string& path)
{
  // A field of a type nlohmann cannot convert still ends in one line.
  return interpretJson(path, [&] { return recordedOptions(path); });
}

}  // namespace clusterlab
