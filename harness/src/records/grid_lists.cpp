#include "records/grid_lists.hpp"

#include "cluster/knobs.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace clusterlab {
namespace {

using nlohmann::json;

// One value of a grid list read back, its type and range checked before
// the conversion (get<uint32_t> would wrap -1 to 4294967295).
template <class T> T listValue(const json& v, const char* key)
{
  const auto wrong = [&](const char* what) {
    return std::runtime_error(std::string("the grid's list '") + key + "' holds " + v.dump().substr(0, 40) + ", not " +
                              what);
  };
  if constexpr(std::is_same_v<T, std::string>)
  {
    if(!v.is_string())
      throw wrong("a text");
    return v.get<std::string>();
  }
  else if constexpr(std::is_same_v<T, uint32_t>)
  {
    if(!v.is_number_unsigned() || v.get<uint64_t>() > UINT32_MAX)
      throw wrong("a count (an integer from 0 to 4294967295)");
    return v.get<uint32_t>();
  }
  else
  {
    if(!v.is_number() || !std::isfinite(v.get<double>()) || std::fabs(v.get<double>()) > 1e30)
      throw wrong("a finite weight");
    return float(v.get<double>());
  }
}

template <class T> std::vector<T> listOf(const json& grid, const char* key)
{
  if(!grid.contains(key) || !grid[key].is_array() || grid[key].empty())
    throw std::runtime_error(std::string("the grid has no list '") + key + "'");
  std::vector<T> values;
  for(const json& v : grid[key])
    values.push_back(listValue<T>(v, key));
  return values;
}

}  // namespace

KnobLists listsFromGridJson(const json& grid)
{
  if(!grid.is_object())
    throw std::runtime_error("the grid is not a JSON object");
  KnobLists l;
  l.scenes            = listOf<std::string>(grid, "scenes");
  l.methods           = listOf<std::string>(grid, "methods");
  l.maxSize           = listOf<uint32_t>(grid, knob::kMaxSize.key);
  l.minSize           = listOf<uint32_t>(grid, knob::kMinSize.key);
  l.underfill         = listOf<float>(grid, knob::kUnderfill.key);
  l.overlap           = listOf<float>(grid, knob::kOverlap.key);
  l.presplit          = listOf<uint32_t>(grid, knob::kPresplit.key);
  l.maxVertices       = listOf<uint32_t>(grid, knob::kMaxVertices.key);
  l.underfillVertices = listOf<float>(grid, knob::kUnderfillVertices.key);
  l.adjacency         = listOf<std::string>(grid, knob::kAdjacency.key);
  if(grid.contains("clusters"))  // sweeps before --clusters have none
  {
    if(!grid["clusters"].is_array())
      throw std::runtime_error("the grid's clusters is not a list");
    for(const json& c : grid["clusters"])
    {
      if(!c.is_object() || !c.contains("name") || !c["name"].is_string() || !c.contains("path") ||
         !c["path"].is_string() || !c.contains("hash") || !c["hash"].is_string())
        throw std::runtime_error("the grid's clusters need a name, a path and a hash");
      l.clusters.push_back({c["name"], c["path"], c["hash"]});
    }
  }
  return l;
}

}  // namespace clusterlab
