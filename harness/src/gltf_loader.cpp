// glTF 2.0 loading through tinygltf: the one file that includes it.
#include "mesh.hpp"

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace clusterlab {
namespace {

using Matrix = std::array<double, 16>;  // column-major, as glTF stores it

Matrix multiply(const Matrix& a, const Matrix& b)
{
  Matrix r{};
  for(int c = 0; c < 4; ++c)
    for(int row = 0; row < 4; ++row)
      for(int k = 0; k < 4; ++k)
        r[size_t(c * 4 + row)] += a[size_t(k * 4 + row)] * b[size_t(c * 4 + k)];
  return r;
}

Matrix nodeMatrix(const tinygltf::Node& node)
{
  Matrix m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  if(node.matrix.size() == 16)
  {
    std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
    return m;
  }
  Matrix t = m, r = m, s = m;
  if(node.translation.size() == 3)
    for(int k = 0; k < 3; ++k)
      t[size_t(12 + k)] = node.translation[size_t(k)];
  if(node.rotation.size() == 4)
  {
    const double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    r = {1 - 2 * (y * y + z * z),
         2 * (x * y + z * w),
         2 * (x * z - y * w),
         0,
         2 * (x * y - z * w),
         1 - 2 * (x * x + z * z),
         2 * (y * z + x * w),
         0,
         2 * (x * z + y * w),
         2 * (y * z - x * w),
         1 - 2 * (x * x + y * y),
         0,
         0,
         0,
         0,
         1};
  }
  if(node.scale.size() == 3)
    for(int k = 0; k < 3; ++k)
      s[size_t(k * 5)] = node.scale[size_t(k)];
  return multiply(t, multiply(r, s));
}

// External files must be inside the glTF file's folder: tinygltf calls this
// for every buffer URI, with the folder prepended.
thread_local std::filesystem::path t_allowedFolder;

bool readFileInsideFolder(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path  file     = fs::weakly_canonical(fs::path(path), ec);
  const fs::path  folder   = fs::weakly_canonical(t_allowedFolder, ec);
  const auto      mismatch = std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
  if(ec || mismatch.first != folder.end())
  {
    if(err)
      *err = "external file '" + path + "' is outside the glTF file's folder";
    return false;
  }
  return tinygltf::ReadWholeFile(out, err, path, user);
}

// Walks the model's nodes into the scene; every failure throws
// std::runtime_error with a one-line reason (without the file's path).
struct Loader
{
  const tinygltf::Model& model;
  GltfScene&             scene;

  [[noreturn]] static void fail(const std::string& message) { throw std::runtime_error(message); }

  // A typed view of an accessor's elements, checked against its buffer.
  void accessorBytes(int index, int expectedType, const unsigned char*& data, size_t& stride, size_t& count,
                     int& componentType)
  {
    if(index < 0 || size_t(index) >= model.accessors.size())
      fail("accessor index out of range");
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    if(a.type != expectedType)
      fail("accessor " + std::to_string(index) + " has an unexpected type");
    if(a.sparse.isSparse)
      fail("sparse accessors are not supported");
    if(a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size())
      fail("accessor " + std::to_string(index) + " has no valid buffer view");
    const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
    if(v.buffer < 0 || size_t(v.buffer) >= model.buffers.size())
      fail("buffer view " + std::to_string(a.bufferView) + " has no valid buffer");
    const size_t componentSize = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType)));
    const size_t components    = size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
    if(componentSize == 0 || components == 0 || componentSize > 8)
      fail("accessor " + std::to_string(index) + " has an invalid component type");
    const size_t elementSize = componentSize * components;
    stride                   = v.byteStride ? v.byteStride : elementSize;
    count                    = a.count;
    componentType            = a.componentType;
    const size_t bufferSize  = model.buffers[size_t(v.buffer)].data.size();
    const size_t end         = count == 0 ? 0 : a.byteOffset + (count - 1) * stride + elementSize;
    if(v.byteOffset > bufferSize || v.byteLength > bufferSize - v.byteOffset || end > v.byteLength)
      fail("accessor " + std::to_string(index) + " reaches outside its buffer");
    data = model.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
  }

  void addPrimitive(const tinygltf::Primitive& prim, const Matrix& world, const std::string& meshName)
  {
    if(prim.extensions.count("KHR_draco_mesh_compression") || prim.extensions.count("EXT_meshopt_compression"))
      fail("mesh '" + meshName + "' uses a compression extension, which is not supported");
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if(mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
    {
      // Points and lines have no surface to trace.
      scene.warnings.push_back("skipping a primitive of mesh '" + meshName + "': mode " + std::to_string(mode) +
                               " is not triangles");
      return;
    }
    const auto position = prim.attributes.find("POSITION");
    if(position == prim.attributes.end())
      fail("mesh '" + meshName + "' has a primitive without POSITION");
    const unsigned char* data   = nullptr;
    size_t               stride = 0, vertexCount = 0;
    int                  componentType = 0;
    accessorBytes(position->second, TINYGLTF_TYPE_VEC3, data, stride, vertexCount, componentType);
    if(componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail("mesh '" + meshName + "' has non-float positions");
    TriangleMesh&  mesh = scene.mesh;
    const uint32_t base = uint32_t(mesh.positions.size());
    for(size_t v = 0; v < vertexCount; ++v)
    {
      float p[3];
      std::memcpy(p, data + v * stride, sizeof(p));
      Vec3 w;
      for(int row = 0; row < 3; ++row)
        w[size_t(row)] = float(world[size_t(row)] * p[0] + world[size_t(4 + row)] * p[1] +
                               world[size_t(8 + row)] * p[2] + world[size_t(12 + row)]);
      if(!std::isfinite(w[0]) || !std::isfinite(w[1]) || !std::isfinite(w[2]))
        fail("mesh '" + meshName + "' has a non-finite vertex position");
      mesh.positions.push_back(w);
    }

    std::vector<uint32_t> indices;
    if(prim.indices >= 0)
    {
      size_t indexCount = 0;
      accessorBytes(prim.indices, TINYGLTF_TYPE_SCALAR, data, stride, indexCount, componentType);
      indices.resize(indexCount);
      for(size_t k = 0; k < indexCount; ++k)
      {
        const unsigned char* e = data + k * stride;
        if(componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
          indices[k] = *e;
        else if(componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        {
          uint16_t i16;
          std::memcpy(&i16, e, 2);
          indices[k] = i16;
        }
        else if(componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
          std::memcpy(&indices[k], e, 4);
        else
          fail("mesh '" + meshName + "' has indices of an invalid component type");
        if(indices[k] >= vertexCount)
          fail("mesh '" + meshName + "' has an index out of range");
      }
    }
    else
    {
      indices.resize(vertexCount);
      for(size_t k = 0; k < vertexCount; ++k)
        indices[k] = uint32_t(k);
    }
    // Strips and fans give n - 2 triangles: strip triangle k is (k, k+1, k+2),
    // its first two corners swapped for odd k so every triangle keeps the
    // strip's winding; fan triangle k is (k, k+1, 0). Nothing is dropped, so
    // triangle ids stay stable.
    const size_t n = indices.size();
    if(mode == TINYGLTF_MODE_TRIANGLES)
      for(size_t k = 0; k + 2 < n; k += 3)
        mesh.triangles.push_back({base + indices[k], base + indices[k + 1], base + indices[k + 2]});
    else if(mode == TINYGLTF_MODE_TRIANGLE_STRIP)
      for(size_t k = 0; k + 2 < n; ++k)
        mesh.triangles.push_back(k % 2 == 0 ? Tri{base + indices[k], base + indices[k + 1], base + indices[k + 2]}
                                            : Tri{base + indices[k + 1], base + indices[k], base + indices[k + 2]});
    else
      for(size_t k = 1; k + 1 < n; ++k)
        mesh.triangles.push_back({base + indices[k], base + indices[k + 1], base + indices[0]});
  }

  void addNode(int index, const Matrix& parent, int depth)
  {
    if(index < 0 || size_t(index) >= model.nodes.size())
      fail("node index out of range");
    if(depth > 256)
      fail("node hierarchy too deep or cyclic");
    const tinygltf::Node& node  = model.nodes[size_t(index)];
    const Matrix          world = multiply(parent, nodeMatrix(node));
    if(node.camera >= 0 && size_t(node.camera) < model.cameras.size() &&
       model.cameras[size_t(node.camera)].type == "perspective")
    {
      // glTF cameras look down -z with +y up, in the node's frame.
      Camera c;
      for(int row = 0; row < 3; ++row)
      {
        c.position[size_t(row)] = float(world[size_t(12 + row)]);
        c.forward[size_t(row)]  = float(-world[size_t(8 + row)]);
        c.up[size_t(row)]       = float(world[size_t(4 + row)]);
      }
      c.yfov = float(model.cameras[size_t(node.camera)].perspective.yfov);
      scene.cameras.push_back(c);
    }
    if(node.mesh >= 0)
    {
      if(size_t(node.mesh) >= model.meshes.size())
        fail("mesh index out of range");
      const tinygltf::Mesh& m = model.meshes[size_t(node.mesh)];
      for(const tinygltf::Primitive& prim : m.primitives)
        addPrimitive(prim, world, m.name);
    }
    for(int child : node.children)
      addNode(child, world, depth + 1);
  }
};

}  // namespace

GltfScene loadGltf(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(!fs::is_regular_file(path, ec))
    throw std::runtime_error(path + ": no such file");
  tinygltf::Model       model;
  tinygltf::TinyGLTF    loader;
  std::string           warning, loadError;
  const bool            binary = fs::path(path).extension() == ".glb";
  tinygltf::FsCallbacks callbacks{&tinygltf::FileExists, &tinygltf::ExpandFilePath, &readFileInsideFolder,
                                  &tinygltf::WriteWholeFile, nullptr};
  t_allowedFolder = fs::absolute(fs::path(path)).parent_path();
  loader.SetFsCallbacks(callbacks);
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &loadError, &warning, path)
                         : loader.LoadASCIIFromFile(&model, &loadError, &warning, path);
  if(!ok)
  {
    const size_t newline = loadError.find('\n');
    throw std::runtime_error(path + ": " +
                             (loadError.empty() ? "not a valid glTF file" : loadError.substr(0, newline)));
  }
  for(const std::string& extension : model.extensionsRequired)
    if(extension == "KHR_draco_mesh_compression" || extension == "EXT_meshopt_compression" ||
       extension == "KHR_mesh_quantization")
      throw std::runtime_error(path + ": requires the extension " + extension + ", which is not supported");
  GltfScene    scene;
  Loader       l{model, scene};
  const Matrix identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  try
  {
    if(!model.scenes.empty())
    {
      const size_t root =
          model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? size_t(model.defaultScene) : 0;
      for(int node : model.scenes[root].nodes)
        l.addNode(node, identity, 0);
    }
    else
      for(const tinygltf::Mesh& mesh : model.meshes)
        for(const tinygltf::Primitive& prim : mesh.primitives)
          l.addPrimitive(prim, identity, mesh.name);
  }
  catch(const std::runtime_error& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
  return scene;
}

}  // namespace clusterlab
