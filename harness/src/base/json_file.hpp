// Reading JSON that anyone may have written: the depth is measured before
// nlohmann's recursive parser sees it (a hostile file nested deep enough
// would exhaust the stack), as for glTF files.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace clusterlab {

// `text` parsed; discarded (is_discarded()) when it is not JSON. Throws
// std::runtime_error starting with `origin` when it is nested deeper than
// kMaxJsonDepth.
nlohmann::json parseJsonText(const std::string& text, const std::string& origin);

// The JSON object in `path`. Throws std::runtime_error starting with the
// path when it cannot be read, is nested too deep or is not a JSON object.
nlohmann::json readJsonObject(const std::string& path);

}  // namespace clusterlab
