#include "cluster/clu_file.hpp"

#include "base/outside_file.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace clusterlab {

// Written to a temporary file beside `path` and renamed over it, so that
// `path` is never a half-written file.
void writeClu(const std::string& path, const Clustering& c)
{
  const std::filesystem::path target(path);
  std::string                 name = ".";  // not "." + ...: GCC 12 warns wrongly (-Wrestrict)
  name += target.filename().string();
  name += ".tmp-" + std::to_string(::getpid());
  const std::filesystem::path temporary = target.parent_path() / name;
  {
    std::ofstream out(temporary, std::ios::binary);
    auto          u32 = [&](uint32_t v) {
      const unsigned char b[4]{uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(v >> 24)};
      out.write(reinterpret_cast<const char*>(b), 4);
    };
    out.write("CLU1", 4);
    u32(uint32_t(c.ranges.size()));
    u32(uint32_t(c.items.size()));
    for(const nvcluster_Range& r : c.ranges)
      u32(r.offset), u32(r.count);
    for(uint32_t item : c.items)
      u32(item);
    out.close();
    if(out)
    {
      std::error_code ec;
      std::filesystem::rename(temporary, target, ec);
      if(!ec)
        return;
    }
  }
  std::error_code ec;
  std::filesystem::remove(temporary, ec);
  throw std::runtime_error(path + ": cannot write");
}

void checkCluFile(const std::string& path)
{
  checkOutsideFile(path, kMaxCluFileBytes);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if(!in)
    throw std::runtime_error(path + ": cannot open");
  const uint64_t size = uint64_t(in.tellg());
  unsigned char  header[12]{};
  in.seekg(0);
  if(size < 12 || !in.read(reinterpret_cast<char*>(header), 12) || std::memcmp(header, "CLU1", 4) != 0)
    throw std::runtime_error(path + ": not a .clu file (no CLU1 header)");
  auto u32 = [&](int at) {
    return uint32_t(header[at]) | uint32_t(header[at + 1]) << 8 | uint32_t(header[at + 2]) << 16 |
           uint32_t(header[at + 3]) << 24;
  };
  const uint32_t clusters = u32(4), items = u32(8);
  if(size != 12 + 8 * uint64_t(clusters) + 4 * uint64_t(items))
    throw std::runtime_error(path + ": the file's size does not match its " + std::to_string(clusters) +
                             " clusters and " + std::to_string(items) + " items");
}

Clustering readClu(const std::string& path, uint32_t triangleCount)
{
  checkOutsideFile(path, kMaxCluFileBytes);
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw std::runtime_error(path + ": cannot open");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t                     at  = 0;
  auto                       u32 = [&] {
    const uint32_t v = uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 |
                       uint32_t(bytes[at + 3]) << 24;
    at += 4;
    return v;
  };
  if(bytes.size() < 12 || std::memcmp(bytes.data(), "CLU1", 4) != 0)
    throw std::runtime_error(path + ": not a .clu file (no CLU1 header)");
  at                      = 4;
  const uint32_t clusters = u32(), items = u32();
  if(bytes.size() != 12 + 8 * uint64_t(clusters) + 4 * uint64_t(items))
    throw std::runtime_error(path + ": the file's size does not match its " + std::to_string(clusters) +
                             " clusters and " + std::to_string(items) + " items");
  if(items != triangleCount)
    throw std::runtime_error(path + ": " + std::to_string(items) + " items, but the scene has " +
                             std::to_string(triangleCount) + " triangles");
  Clustering c;
  c.method = "file";
  c.ranges.resize(clusters);
  for(nvcluster_Range& r : c.ranges)
    r.offset = u32(), r.count = u32();
  c.items.resize(items);
  for(uint32_t& item : c.items)
    item = u32();
  try
  {
    validateClustering(c, triangleCount, 0);
  }
  catch(const std::runtime_error& e)
  {
    throw std::runtime_error(path + ": " + e.what());  // the message names the file, as every other here
  }
  return c;
}

std::string cluFileHash(const std::string& path)
{
  checkOutsideFile(path, kMaxCluFileBytes);
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw std::runtime_error(path + ": cannot open");
  uint64_t hash = 14695981039346656037ull;  // FNV-1a's offset basis and prime
  char     block[65536];
  while(in.read(block, sizeof(block)) || in.gcount() > 0)
  {
    for(std::streamsize k = 0; k < in.gcount(); ++k)
      hash = (hash ^ uint64_t(uint8_t(block[k]))) * 1099511628211ull;
    if(in.eof())
      break;
  }
  char text[32];
  std::snprintf(text, sizeof(text), "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace clusterlab
