#include "scene/gltf_file.hpp"

#include "base/json_depth.hpp"
#include "scene/gltf_limits.hpp"
#include "scene/gltf_references.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace clusterlab {
namespace {

[[noreturn]] void fail(const std::string& message)
{
  throw std::runtime_error(message);
}

uint32_t readU32(const std::vector<unsigned char>& bytes, size_t offset)
{
  // GLB is little-endian; assembled byte by byte, so the host's order does not matter.
  return uint32_t(bytes[offset]) | uint32_t(bytes[offset + 1]) << 8 | uint32_t(bytes[offset + 2]) << 16 |
         uint32_t(bytes[offset + 3]) << 24;
}

// What tinygltf's parser cannot be trusted with: its depth, then (parsed
// once more, which the depth bound makes safe) its index and offset fields.
void checkJson(std::string_view json)
{
  if(jsonNestedDeeperThan(json, kMaxJsonDepth))
    fail("its JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels (the loader's limit)");
  checkGltfReferences(json);
}

// The GLB header and chunk layout (glTF 2.0, "Binary glTF Layout"): version 2,
// a declared length within the file, a JSON chunk first, and a BIN chunk, if
// any, whose header and data lie inside the declared length (tinygltf checks
// the data but not its 8-byte header).
void checkGlb(const std::vector<unsigned char>& bytes)
{
  if(bytes.size() < 20)
    fail("the GLB file is shorter than its 20-byte header");
  const uint32_t version = readU32(bytes, 4);
  if(version != 2)
    fail("GLB version " + std::to_string(version) + " is not supported (glTF 2.0 files are version 2)");
  const uint64_t length = readU32(bytes, 8), jsonLength = readU32(bytes, 12);
  if(length > bytes.size())
    fail("the GLB header declares " + std::to_string(length) + " bytes, but the file has " +
         std::to_string(bytes.size()));
  if(readU32(bytes, 16) != 0x4E4F534Au)
    fail("the first GLB chunk is not JSON");
  const uint64_t jsonEnd = 20 + jsonLength;
  if(jsonEnd > length)
    fail("the GLB JSON chunk reaches past the declared length");
  if(jsonEnd < length)
  {
    if(jsonEnd + 8 > length || jsonEnd + 8 + readU32(bytes, size_t(jsonEnd)) > length)
      fail("the GLB BIN chunk reaches past the declared length");
  }
  checkJson(std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, size_t(jsonLength)));
}

}  // namespace

std::string notRegularFileReason(const std::filesystem::path& path)
{
  namespace fs = std::filesystem;
  std::error_code       ec;
  const fs::file_status status = fs::status(path, ec);
  switch(status.type())
  {
  case fs::file_type::regular:
    return "";
  case fs::file_type::not_found:
    return "no such file";
  case fs::file_type::directory:
    return "is a directory, not a file";
  case fs::file_type::fifo:
    return "is a FIFO, not a regular file";
  case fs::file_type::block:
  case fs::file_type::character:
    return "is a device, not a regular file";
  case fs::file_type::socket:
    return "is a socket, not a regular file";
  default:
    return ec ? "cannot be examined (" + ec.message() + ")" : "is not a regular file";
  }
}

GltfBytes readGltfFile(const std::filesystem::path& path)
{
  if(const std::string reason = notRegularFileReason(path); !reason.empty())
    fail(reason);
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if(ec)
    fail("cannot be read (" + ec.message() + ")");
  if(size > kMaxGltfFileBytes)
    fail("is larger than 4 GiB, the most a glTF file can hold here");
  if(size == 0)
    fail("is empty, not a glTF file");
  GltfBytes     file;
  std::ifstream in(path, std::ios::binary);
  file.bytes.resize(size_t(size));
  if(!in.read(reinterpret_cast<char*>(file.bytes.data()), std::streamsize(size)))
    fail("cannot be read");
  file.binary = size >= 4 && std::memcmp(file.bytes.data(), "glTF", 4) == 0;
  if(file.binary)
    checkGlb(file.bytes);
  else
    checkJson(std::string_view(reinterpret_cast<const char*>(file.bytes.data()), file.bytes.size()));
  return file;
}

}  // namespace clusterlab
