#include "base/json_file.hpp"

#include "base/json_depth.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace clusterlab {

nlohmann::json parseJsonText(const std::string& text, const std::string& origin)
{
  if(jsonNestedDeeperThan(text, kMaxJsonDepth))
    throw std::runtime_error(origin + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  return nlohmann::json::parse(text, nullptr, false);
}

nlohmann::json readJsonObject(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw std::runtime_error(path + ": cannot be read");
  const std::string    text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const nlohmann::json parsed = parseJsonText(text, path);
  if(parsed.is_discarded() || !parsed.is_object())
    throw std::runtime_error(path + ": not a JSON object");
  return parsed;
}

}  // namespace clusterlab
