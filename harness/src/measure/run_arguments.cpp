#include "measure/run_arguments.hpp"

#include "base/cpu_pin.hpp"
#include "base/float_text.hpp"
#include "cluster/knobs.hpp"
#include "trace/views.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <type_traits>

namespace clusterlab {
namespace {

std::string number(double value)
{
  return shortestFloatText(value);
}

std::string valueText(const ConfigValue& v)
{
  if(const auto* u = std::get_if<uint32_t>(&v.value))
    return std::to_string(*u);
  if(const auto* f = std::get_if<float>(&v.value))
    return number(double(*f));
  return std::get<std::string>(v.value);
}

template <class T> std::string ifChanged(const char* name, T value, T byDefault)
{
  if(value == byDefault)
    return "";
  if constexpr(std::is_integral_v<T>)
    return std::string(" ") + name + " " + std::to_string(value);
  else
    return std::string(" ") + name + " " + number(double(value));
}

}  // namespace

std::string shellQuote(const std::string& word)
{
  if(!word.empty() &&
     word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%") ==
         std::string::npos)
    return word;
  std::string quoted = "'";
  for(char c : word)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string runArguments(const RunOptions& o)
{
  const RunOptions      byDefault;
  const ClusterSettings none;
  std::string           text = std::string(option::kScene) + " " + shellQuote(o.scene);
  // The sizes and the two costs always, first: they are what a reader
  // looks for; the other knobs when they differ from the defaults.
  const KnobName always[]{knob::kMinSize, knob::kMaxSize, knob::kUnderfill, knob::kOverlap};
  for(const KnobName& k : always)
    text += std::string(" ") + k.option + " " + valueText(knobValue(k, o.cluster));
  for(const KnobName& k : knobNames())
  {
    const ConfigValue value  = knobValue(k, o.cluster);
    const bool        listed = std::find_if(std::begin(always), std::end(always), [&](const KnobName& a) {
                          return std::string(a.key) == k.key;
                        }) != std::end(always);
    if(!listed && value.value != knobValue(k, none).value)
      text += std::string(" ") + k.option + " " + valueText(value);
  }
  if(o.trianglesGiven)
    text += std::string(" ") + option::kTriangles + " " + std::to_string(o.triangles);
  // --clusters without --method measures the files alone.
  if(!o.methods.empty() && (o.methods != byDefault.methods || !o.clusterFiles.empty()))
  {
    std::string list;
    for(const std::string& m : o.methods)
      list += (list.empty() ? "" : ",") + m;
    text += std::string(" ") + option::kMethod + " " + shellQuote(list);
  }
  for(const NamedClusters& file : o.clusterFiles)
    text += std::string(" ") + option::kClusters + " " + shellQuote(file.name + "=" + file.path);
  text += ifChanged(option::kWidth, o.trace.width, byDefault.trace.width);
  text += ifChanged(option::kHeight, o.trace.height, byDefault.trace.height);
  if(o.viewsGiven)
    text += std::string(" ") + option::kViews + " " + std::to_string(o.views);
  if(o.up != UpAxis::y)
    text += std::string(" ") + option::kUp + " " + upAxisName(o.up);
  for(const Camera& camera : o.cameras)
    text += std::string(" ") + option::kCamera + " " + cameraText(camera);
  text += ifChanged(option::kAoSamples, o.trace.aoSamples, byDefault.trace.aoSamples);
  text += ifChanged(option::kAoDistance, o.trace.aoDistance, byDefault.trace.aoDistance);
  text += ifChanged(option::kThreads, o.trace.threads, byDefault.trace.threads);
  if(!o.pinCpus.empty())
    text += std::string(" ") + option::kPin + " " + cpuListText(o.pinCpus);
  text += ifChanged(option::kPackets, o.trace.packets, byDefault.trace.packets);
  text += ifChanged(option::kRepeat, o.repeats, byDefault.repeats);
  if(o.repeatUntil > 0)
  {
    text += ifChanged(option::kRepeatUntil, o.repeatUntil, byDefault.repeatUntil);
    text += ifChanged(option::kMaxRepeats, o.maxRepeats, byDefault.maxRepeats);
    text += ifChanged(option::kRepeatSeconds, o.repeatSeconds, byDefault.repeatSeconds);
  }
  if(!o.embreeConfig.empty())
    text += std::string(" ") + option::kEmbreeConfig + " " + shellQuote(o.embreeConfig);
  return text;
}

}  // namespace clusterlab
