#include "base/float_text.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>

namespace clusterlab {

std::string shortestFloatText(double value)
{
  const float target = float(value);
  char        text[64];
  for(int digits = 1; digits <= 9; ++digits)
  {
    std::snprintf(text, sizeof(text), "%.*g", digits, double(target));
    if(std::strtof(text, nullptr) == target)
      return text;
  }
  return text;  // 9 digits always read back; NaN and infinities print as such
}

std::string configValueText(const nlohmann::json& value)
{
  if(value.is_number_float())
    return shortestFloatText(value.get<double>());
  return value.is_string() ? value.get<std::string>() : value.dump();
}

std::string configText(const nlohmann::json& config)
{
  std::string text;
  for(auto it = config.begin(); it != config.end(); ++it)
    text += (text.empty() ? "" : " ") + it.key() + "=" + configValueText(it.value());
  return text.empty() ? "(no config)" : text;
}

}  // namespace clusterlab
