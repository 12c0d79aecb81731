// libFuzzer target: the bytes as a scene file (a GLB when they start with
// "glTF", a .gltf JSON text otherwise, as the loader tells them apart).
#include "fuzz_files.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/mesh.hpp"
#include "scene_guarantees.hpp"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  using namespace clusterlab;
  const std::string path = fuzz::writeFuzzFile("scene.glb", data, size);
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
