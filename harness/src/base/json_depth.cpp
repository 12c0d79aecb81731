#include "base/json_depth.hpp"

namespace clusterlab {

bool jsonNestedDeeperThan(std::string_view text, size_t limit)
{
  size_t depth    = 0;
  bool   inString = false;
  for(size_t k = 0; k < text.size(); ++k)
  {
    const char c = text[k];
    if(inString)
    {
      if(c == '\\')
        ++k;  // the escaped character, a quote or a backslash among them
      else if(c == '"')
        inString = false;
      continue;
    }
    if(c == '"')
      inString = true;
    else if(c == '[' || c == '{')
    {
      if(++depth > limit)
        return true;
    }
    else if((c == ']' || c == '}') && depth > 0)
      --depth;
  }
  return false;
}

}  // namespace clusterlab
