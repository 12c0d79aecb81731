#include "cluster/knobs.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace clusterlab {
namespace {

// The field of each knob: a count, a weight or the adjacency.
uint32_t* countOf(const KnobName& knob, ClusterSettings& s)
{
  const std::string key = knob.key;
  if(key == knob::kMaxSize.key)
    return &s.maxSize;
  if(key == knob::kMinSize.key)
    return &s.minSize;
  if(key == knob::kPresplit.key)
    return &s.presplit;
  if(key == knob::kMaxVertices.key)
    return &s.maxVertices;
  return nullptr;
}

float* weightOf(const KnobName& knob, ClusterSettings& s)
{
  const std::string key = knob.key;
  if(key == knob::kUnderfill.key)
    return &s.underfill;
  if(key == knob::kOverlap.key)
    return &s.overlap;
  if(key == knob::kUnderfillVertices.key)
    return &s.underfillVertices;
  return nullptr;
}

const KnobName* findKnob(const std::string& key)
{
  for(const KnobName& k : knobNames())
    if(key == k.key)
      return &k;
  return nullptr;
}

// A config value as a number, whichever alternative holds it.
bool numberOf(const ConfigValue& v, double& number)
{
  if(const auto* u = std::get_if<uint32_t>(&v.value))
    return number = *u, true;
  if(const auto* f = std::get_if<float>(&v.value))
    return number = double(*f), true;
  return false;
}

}  // namespace

const std::vector<KnobName>& knobNames()
{
  static const std::vector<KnobName> names{knob::kMaxSize,           knob::kMinSize,  knob::kUnderfill,
                                           knob::kOverlap,           knob::kPresplit, knob::kMaxVertices,
                                           knob::kUnderfillVertices, knob::kAdjacency};
  return names;
}

ConfigValue knobValue(const KnobName& knob, const ClusterSettings& settings)
{
  ClusterSettings s = settings;
  if(const uint32_t* count = countOf(knob, s))
    return {knob.key, *count};
  if(const float* weight = weightOf(knob, s))
    return {knob.key, *weight};
  return {knob.key, adjacencyName(s.adjacency)};
}

void setKnob(ClusterSettings& settings, const ConfigValue& value)
{
  const KnobName* knob = findKnob(value.key);
  if(knob == nullptr)
    throw std::runtime_error("'" + value.key + "' is not a clustering knob");
  double number = 0.0;
  if(uint32_t* count = countOf(*knob, settings))
  {
    if(!numberOf(value, number) || !(number >= 0) || number > double(std::numeric_limits<uint32_t>::max()) ||
       std::floor(number) != number)
      throw std::runtime_error(value.key + " must be a count");
    *count = uint32_t(number);
    return;
  }
  if(float* weight = weightOf(*knob, settings))
  {
    if(!numberOf(value, number))
      throw std::runtime_error(value.key + " must be a number");
    *weight = float(number);
    return;
  }
  const std::string* text   = std::get_if<std::string>(&value.value);
  const auto         parsed = text ? parseAdjacency(*text) : std::nullopt;
  if(!parsed)
    throw std::runtime_error("unknown " + value.key + (text ? " '" + *text + "'" : std::string()));
  settings.adjacency = *parsed;
}

}  // namespace clusterlab
