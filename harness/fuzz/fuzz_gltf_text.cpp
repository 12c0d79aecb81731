// libFuzzer target: a .gltf JSON text with an external buffer. The input is
// the JSON, a NUL byte, then the bytes of "buffer.bin", written beside it, so
// that a buffer URI "buffer.bin" reads the second part (data: URIs in the
// JSON are exercised too). Without a NUL the whole input is the JSON.
#include "fuzz_files.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/mesh.hpp"
#include "scene_guarantees.hpp"

#include <algorithm>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  using namespace clusterlab;
  const uint8_t*    end    = data + size;
  const uint8_t*    split  = std::find(data, end, uint8_t(0));
  const uint8_t*    buffer = split == end ? end : split + 1;
  const std::string path   = fuzz::writeFuzzFile("scene.gltf", data, size_t(split - data));
  fuzz::writeFuzzFile("buffer.bin", buffer, size_t(end - buffer));
  try
  {
    fuzz::requireSceneGuarantees(loadGltf(path));
  }
  catch(const std::runtime_error& e)
  {
    fuzz::requireClearMessage(e.what(), path, data, size);
  }
  return 0;
}
