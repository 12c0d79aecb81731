#include "records/record_key.hpp"

#include <stdexcept>

namespace clusterlab {

using nlohmann::json;

std::string keyOf(const std::string& sceneName, const std::string& method, const json& config)
{
  return sceneName + " " + method + " " + config.dump();
}

std::string recordKey(const json& record)
{
  if(!record.is_object() || !record.contains("scene") || !record["scene"].is_string() || !record.contains("method") ||
     !record["method"].is_string() || !record.contains("config") || !record["config"].is_object())
    throw std::runtime_error("a record without scene, method or config");
  return keyOf(record["scene"].get<std::string>(), record["method"].get<std::string>(), record["config"]);
}

}  // namespace clusterlab
