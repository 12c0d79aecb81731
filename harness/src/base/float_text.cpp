#include "base/float_text.hpp"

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

}  // namespace clusterlab
