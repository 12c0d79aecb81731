#include "base/json_file.hpp"

#include "base/json_depth.hpp"

#include <stdexcept>

namespace clusterlab {

nlohmann::json parseJsonText(const std::string& text, const std::string& origin)
{
  if(jsonNestedDeeperThan(text, kMaxJsonDepth))
    throw std::runtime_error(origin + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  return nlohmann::json::parse(text, nullptr, false);
}

nlohmann::json readJsonObject(const std::string& path, uint64_t maxBytes)
{
  const nlohmann::json parsed = parseJsonText(readOutsideFile(path, maxBytes), path);
  if(parsed.is_discarded() || !parsed.is_object())
    throw std::runtime_error(path + ": not a JSON object");
  return parsed;
}

std::string jsonErrorText(const nlohmann::json::exception& e)
{
  const std::string text = e.what();
  const size_t      tag  = text.find("] ");
  return text.rfind("[json.exception.", 0) == 0 && tag != std::string::npos ? text.substr(tag + 2) : text;
}

}  // namespace clusterlab
