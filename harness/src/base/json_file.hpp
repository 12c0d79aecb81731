// Reading JSON that anyone may have written: the file through the bounded
// reader (base/outside_file.hpp), its depth measured before nlohmann's
// recursive parser sees it (a hostile file nested deep enough would exhaust
// the stack), as for glTF files, and a type error of nlohmann's turned into
// one line that names the file.
#pragma once

#include "base/outside_file.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace clusterlab {

// `text` parsed; discarded (is_discarded()) when it is not JSON. Throws
// std::runtime_error starting with `origin` when it is nested deeper than
// kMaxJsonDepth.
nlohmann::json parseJsonText(const std::string& text, const std::string& origin);

// The JSON object in `path`. Throws std::runtime_error starting with the
// path when it cannot be read (not a regular file, larger than `maxBytes`),
// is nested too deep or is not a JSON object.
nlohmann::json readJsonObject(const std::string& path, uint64_t maxBytes = kMaxRecordFileBytes);

// nlohmann's message without its "[json.exception.type_error.302] " tag:
// "type must be number, but is string".
std::string jsonErrorText(const nlohmann::json::exception& e);

// Runs `read`, which interprets JSON read from `origin`; a JSON exception it
// throws (a field of the wrong type) becomes std::runtime_error "ORIGIN: a
// field of the wrong type (type must be number, but is string)".
template <class Read> auto interpretJson(const std::string& origin, Read&& read) -> decltype(read())
{
  try
  {
    return read();
  }
  catch(const nlohmann::json::exception& e)
  {
    throw std::runtime_error(origin + ": a field of the wrong type (" + jsonErrorText(e) + ")");
  }
}

}  // namespace clusterlab
