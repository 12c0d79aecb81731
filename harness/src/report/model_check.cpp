#include "report/model_check.hpp"

#include <cstdio>

namespace clusterlab {

std::vector<Disagreement> disagreements(const std::vector<ModelAndClock>& methods)
{
  std::vector<Disagreement> found;
  for(size_t i = 0; i < methods.size(); ++i)
    for(size_t j = 0; j < methods.size(); ++j)
    {
      const ModelAndClock &a = methods[i], &b = methods[j];
      if(a.modelled < b.modelled && a.measured.high < b.measured.low)
        found.push_back({a, b});
    }
  return found;
}

std::string disagreementLine(const std::string& kind, const std::vector<Disagreement>& found)
{
  if(found.empty())
    return "";
  const Disagreement& d = found.front();
  char                line[512];
  std::snprintf(line, sizeof(line),
                "model and clock disagree on %s rays: %s is modelled cheaper than %s (cost ratio %.3f < %.3f) but "
                "measured slower (two-level/flat throughput %.3f, %.3f-%.3f, against %.3f, %.3f-%.3f)",
                kind.c_str(), d.cheaper.method.c_str(), d.dearer.method.c_str(), d.cheaper.modelled, d.dearer.modelled,
                d.cheaper.measured.ratio, d.cheaper.measured.low, d.cheaper.measured.high, d.dearer.measured.ratio,
                d.dearer.measured.low, d.dearer.measured.high);
  std::string text = line;
  if(found.size() > 1)
    text += "; and " + std::to_string(found.size() - 1) + " more pair(s)";
  return text;
}

}  // namespace clusterlab
