// What identifies a sweep point's record: its scene's name, its method and
// its config, as one text. A light module (no Embree, no options), so that
// the readers of points.jsonl and their fuzz target need nothing more.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace clusterlab {

// "SCENE METHOD CONFIG" with the config as compact JSON.
std::string keyOf(const std::string& sceneName, const std::string& method, const nlohmann::json& config);

// The key of a record read back (points.jsonl): the same text as
// SweepPoint::key for the point that made it. Throws std::runtime_error when
// the record has no scene, method or config.
std::string recordKey(const nlohmann::json& record);

}  // namespace clusterlab
