#include "scene/gltf_references.hpp"

#include "scene/gltf_limits.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace clusterlab {
namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& message)
{
  throw std::runtime_error(message);
}

// A JSON value as the message shows it, short: a long string is cut.
std::string shown(const Json& value)
{
  std::string text = value.dump();
  if(text.size() > 40)
    text = text.substr(0, 37) + "...";
  return text;
}

// The value of `field` when it is a non-negative integer of at most `max`,
// refused otherwise; `where` is its path in the file ("nodes[3].mesh").
uint64_t checkedInteger(const Json& field, const std::string& where, uint64_t max, const std::string& meaning)
{
  if(!field.is_number_integer())
    fail(where + " is " + shown(field) + ", not an integer");
  const bool negative = !field.is_number_unsigned() && field.get<int64_t>() < 0;
  if(negative || field.get<uint64_t>() > max)
    fail(where + " is " + shown(field) + ", not " + meaning);
  return field.get<uint64_t>();
}

struct ReferenceChecker
{
  const Json& doc;

  // How many elements the top-level array `name` has (0 when absent).
  size_t count(const char* name) const
  {
    const auto it = doc.find(name);
    return it != doc.end() && it->is_array() ? it->size() : 0;
  }

  void reference(const Json& field, const std::string& where, const char* target) const
  {
    const size_t      size    = count(target);
    const std::string meaning = std::string("an index of ") + target + " (there are " + std::to_string(size) + ")";
    checkedInteger(field, where, size == 0 ? 0 : size - 1, meaning);
    if(size == 0)
      fail(where + " is " + shown(field) + ", not " + meaning);
  }
  void optionalReference(const Json& object, const char* key, const std::string& where, const char* target) const
  {
    if(const auto it = object.find(key); it != object.end())
      reference(*it, where + "." + key, target);
  }
  static void optionalInteger(const Json& object, const char* key, const std::string& where, uint64_t min, uint64_t max)
  {
    const auto it = object.find(key);
    if(it == object.end())
      return;
    const std::string name = where + "." + key;
    const std::string range =
        "in " + std::to_string(min) + " to " + std::to_string(max) + (max == kMaxGltfFileBytes ? " (4 GiB)" : "");
    if(checkedInteger(*it, name, max, range) < min)
      fail(name + " is " + shown(*it) + ", not " + range);
  }
  static void optionalSize(const Json& object, const char* key, const std::string& where)
  {
    optionalInteger(object, key, where, 0, kMaxGltfFileBytes);
  }

  // Each element of the top-level array `name`, checked as an object.
  template <class Check> void eachOf(const char* name, Check check) const
  {
    const auto it = doc.find(name);
    if(it == doc.end())
      return;
    if(!it->is_array())
      fail(std::string(name) + " is not an array");
    for(size_t k = 0; k < it->size(); ++k)
    {
      const std::string where = std::string(name) + "[" + std::to_string(k) + "]";
      if(!(*it)[k].is_object())
        fail(where + " is not an object");
      check((*it)[k], where);
    }
  }
  // Each element of the array `key` of `object`, if present, as a reference to `target`.
  void referenceList(const Json& object, const char* key, const std::string& where, const char* target) const
  {
    const auto it = object.find(key);
    if(it == object.end())
      return;
    const std::string name = where + "." + key;
    if(!it->is_array())
      fail(name + " is not an array");
    for(size_t k = 0; k < it->size(); ++k)
      reference((*it)[k], name + "[" + std::to_string(k) + "]", target);
  }
  // The values of the object `key` of `object` (a primitive's attributes, a
  // morph target), as references to accessors.
  void accessorMap(const Json& object, const std::string& where) const
  {
    if(!object.is_object())
      fail(where + " is not an object");
    for(const auto& [name, value] : object.items())
      reference(value, where + "." + name, "accessors");
  }

  void primitive(const Json& p, const std::string& where) const
  {
    if(!p.is_object())
      fail(where + " is not an object");
    if(const auto it = p.find("attributes"); it != p.end())
      accessorMap(*it, where + ".attributes");
    optionalReference(p, "indices", where, "accessors");
    optionalReference(p, "material", where, "materials");
    optionalInteger(p, "mode", where, 0, 6);
    if(const auto it = p.find("targets"); it != p.end())
    {
      if(!it->is_array())
        fail(where + ".targets is not an array");
      for(size_t k = 0; k < it->size(); ++k)
        accessorMap((*it)[k], where + ".targets[" + std::to_string(k) + "]");
    }
  }

  void sparsePart(const Json& sparse, const char* key, const std::string& where) const
  {
    const auto it = sparse.find(key);
    if(it == sparse.end())
      return;
    const std::string name = where + "." + key;
    if(!it->is_object())
      fail(name + " is not an object");
    optionalReference(*it, "bufferView", name, "bufferViews");
    optionalSize(*it, "byteOffset", name);
  }

  void check() const
  {
    // The arrays first, so that a reference into one of the wrong type is not
    // reported as out of range.
    for(const char* name :
        {"scenes", "nodes", "meshes", "accessors", "bufferViews", "buffers", "cameras", "materials", "skins"})
      if(const auto it = doc.find(name); it != doc.end() && !it->is_array())
        fail(std::string(name) + " is not an array");
    if(const auto it = doc.find("scene"); it != doc.end())
      reference(*it, "scene", "scenes");
    eachOf("scenes", [&](const Json& s, const std::string& where) { referenceList(s, "nodes", where, "nodes"); });
    eachOf("nodes", [&](const Json& n, const std::string& where) {
      referenceList(n, "children", where, "nodes");
      optionalReference(n, "mesh", where, "meshes");
      optionalReference(n, "camera", where, "cameras");
      optionalReference(n, "skin", where, "skins");
    });
    eachOf("meshes", [&](const Json& m, const std::string& where) {
      const auto it = m.find("primitives");
      if(it == m.end())
        return;
      if(!it->is_array())
        fail(where + ".primitives is not an array");
      for(size_t k = 0; k < it->size(); ++k)
        primitive((*it)[k], where + ".primitives[" + std::to_string(k) + "]");
    });
    eachOf("accessors", [&](const Json& a, const std::string& where) {
      optionalReference(a, "bufferView", where, "bufferViews");
      optionalSize(a, "byteOffset", where);
      optionalSize(a, "count", where);
      if(const auto it = a.find("sparse"); it != a.end())
      {
        if(!it->is_object())
          fail(where + ".sparse is not an object");
        optionalSize(*it, "count", where + ".sparse");
        sparsePart(*it, "indices", where + ".sparse");
        sparsePart(*it, "values", where + ".sparse");
      }
    });
    eachOf("bufferViews", [&](const Json& v, const std::string& where) {
      optionalReference(v, "buffer", where, "buffers");
      optionalSize(v, "byteOffset", where);
      optionalSize(v, "byteLength", where);
      optionalInteger(v, "byteStride", where, 4, 252);  // glTF 2.0: bufferView.byteStride
    });
    eachOf("buffers", [&](const Json& b, const std::string& where) { optionalSize(b, "byteLength", where); });
    eachOf("skins", [&](const Json& s, const std::string& where) {
      referenceList(s, "joints", where, "nodes");
      optionalReference(s, "skeleton", where, "nodes");
      optionalReference(s, "inverseBindMatrices", where, "accessors");
    });
  }
};

}  // namespace

void checkGltfReferences(std::string_view json)
{
  const Json doc = Json::parse(json.begin(), json.end(), nullptr, /*allow_exceptions=*/false);
  if(doc.is_discarded() || !doc.is_object())
    return;  // tinygltf's parser says what is wrong
  ReferenceChecker{doc}.check();
}

}  // namespace clusterlab
