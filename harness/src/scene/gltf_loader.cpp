// glTF 2.0 loading through tinygltf: the one file that includes it.
#include "scene/gltf_loader.hpp"
#include "scene/gltf_file.hpp"
#include "scene/gltf_limits.hpp"
#include "scene/mesh.hpp"

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <utility>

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

// A reason the loader gives, without the file's path: told apart from the
// exceptions of tinygltf and the standard library, whose text is not for users.
struct GltfError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& message)
{
  throw GltfError(message);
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
      *err = "is outside the glTF file's folder";  // tinygltf puts the path before it
    return false;
  }
  // Checked before opening: a FIFO would block the open, a directory or a
  // device is no buffer.
  std::string reason = notRegularFileReason(file);
  if(reason.empty())
  {
    const auto size = fs::file_size(file, ec);  // uintmax_t(-1) on an error
    if(ec)
      reason = "cannot be read (" + ec.message() + ")";
    else if(size > kMaxGltfFileBytes)
      reason = "is larger than 4 GiB";
  }
  if(!reason.empty())
  {
    if(err)
      *err = reason;  // tinygltf puts the path before it
    return false;
  }
  return tinygltf::ReadWholeFile(out, err, path, user);
}

// tinygltf's own test opens the file, which blocks on a FIFO; whether the
// file can be used is readFileInsideFolder's question.
bool fileExistsWithoutOpening(const std::string& path, void*)
{
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

// Extensions that change only appearance, which the loader ignores anyway; any
// other required extension refuses the file (glTF 2.0, "Specifying Extensions").
bool ignorableExtension(const std::string& name)
{
  static const char* const kIgnorable[] = {"KHR_texture_transform", "KHR_texture_basisu", "KHR_lights_punctual",
                                           "EXT_texture_webp",      "EXT_texture_avif",   "KHR_xmp_json_ld"};
  if(name.rfind("KHR_materials_", 0) == 0)
    return true;
  return std::find(std::begin(kIgnorable), std::end(kIgnorable), name) != std::end(kIgnorable);
}

// An optional reference (-1 when absent) must name an element; tinygltf gives
// -1 for both an absent and an explicit -1.
void checkOptionalIndex(int index, size_t size, const std::string& what)
{
  if(index < -1 || (index >= 0 && size_t(index) >= size))
    fail(what + " " + std::to_string(index) + " is out of range (there are " + std::to_string(size) + ")");
}

struct Instance
{
  int    node = -1;  // -1: a mesh of a file without scenes
  int    mesh = -1;
  Matrix world{};
};

// What a primitive adds to the scene, counted before anything is allocated.
struct PrimitiveSize
{
  uint64_t vertices = 0, triangles = 0;
};

// Walks the model's nodes into the scene; every failure throws GltfError with
// a one-line reason (without the file's path).
struct Loader
{
  const tinygltf::Model& model;
  GltfScene&             scene;

  struct AccessorView
  {
    const unsigned char* data          = nullptr;
    size_t               stride        = 0;
    size_t               count         = 0;
    int                  componentType = 0;
  };

  // A typed view of an accessor's elements, checked against its buffer with
  // no sum or product that can wrap.
  AccessorView accessorBytes(int index, int expectedType) const
  {
    if(index < 0 || size_t(index) >= model.accessors.size())
      fail("accessor index " + std::to_string(index) + " is out of range");
    const tinygltf::Accessor& a    = model.accessors[size_t(index)];
    const std::string         name = "accessor " + std::to_string(index);
    if(a.type != expectedType)
      fail(name + " has an unexpected type");
    if(a.sparse.isSparse)
      fail("sparse accessors are not supported");
    if(a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size())
      fail(name + " has no valid buffer view");
    const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
    if(v.buffer < 0 || size_t(v.buffer) >= model.buffers.size())
      fail("buffer view " + std::to_string(a.bufferView) + " has no valid buffer");
    const size_t componentSize = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType)));
    const size_t components    = size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
    if(componentSize == 0 || components == 0 || componentSize > 8)
      fail(name + " has an invalid component type");
    const size_t elementSize = componentSize * components;
    if(v.byteStride != 0 && v.byteStride < elementSize)
      fail("buffer view " + std::to_string(a.bufferView) + " has a byteStride of " + std::to_string(v.byteStride) +
           ", smaller than the " + std::to_string(elementSize) + "-byte elements of " + name);
    const std::vector<unsigned char>& buffer = model.buffers[size_t(v.buffer)].data;
    if(v.byteOffset > buffer.size() || v.byteLength > buffer.size() - v.byteOffset)
      fail("buffer view " + std::to_string(a.bufferView) + " reaches outside its buffer");
    AccessorView view{nullptr, v.byteStride ? v.byteStride : elementSize, a.count, a.componentType};
    // The last element ends at byteOffset + (count - 1) * stride + elementSize.
    if(view.count > 0 && (a.byteOffset > v.byteLength || elementSize > v.byteLength - a.byteOffset ||
                          view.count - 1 > (v.byteLength - a.byteOffset - elementSize) / view.stride))
      fail(name + " reaches outside its buffer view (" + std::to_string(view.count) + " elements)");
    view.data = buffer.data() + v.byteOffset + a.byteOffset;
    return view;
  }

  static int primitiveMode(const tinygltf::Primitive& prim)
  {
    return prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  }
  static bool hasSurface(int mode)
  {
    return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
           mode == TINYGLTF_MODE_TRIANGLE_FAN;
  }

  // Checks what can be checked without reading elements, and counts.
  PrimitiveSize primitiveSize(const tinygltf::Primitive& prim, const std::string& meshName) const
  {
    if(prim.extensions.count("KHR_draco_mesh_compression") || prim.extensions.count("EXT_meshopt_compression"))
      fail("mesh '" + meshName + "' uses a compression extension, which is not supported");
    checkOptionalIndex(prim.material, model.materials.size(), "mesh '" + meshName + "': material");
    const int mode = primitiveMode(prim);
    if(!hasSurface(mode))
      return {};
    const auto position = prim.attributes.find("POSITION");
    if(position == prim.attributes.end())
      fail("mesh '" + meshName + "' has a primitive without POSITION");
    const AccessorView positions = accessorBytes(position->second, TINYGLTF_TYPE_VEC3);
    if(positions.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail("mesh '" + meshName + "' has non-float positions");
    checkOptionalIndex(prim.indices, model.accessors.size(), "mesh '" + meshName + "': index accessor");
    const size_t n = prim.indices >= 0 ? accessorBytes(prim.indices, TINYGLTF_TYPE_SCALAR).count : positions.count;
    if(mode == TINYGLTF_MODE_TRIANGLES && n % 3 != 0)
      fail("mesh '" + meshName + "' has " + std::to_string(n) + (prim.indices >= 0 ? " indices" : " vertices") +
           ", not a multiple of 3 for TRIANGLES");
    return {positions.count, mode == TINYGLTF_MODE_TRIANGLES ? n / 3 : (n >= 3 ? n - 2 : 0)};
  }

  std::vector<uint32_t> readIndices(const tinygltf::Primitive& prim, size_t vertexCount,
                                    const std::string& meshName) const
  {
    std::vector<uint32_t> indices;
    if(prim.indices < 0)
    {
      indices.resize(vertexCount);
      for(size_t k = 0; k < vertexCount; ++k)
        indices[k] = uint32_t(k);
      return indices;
    }
    const AccessorView view = accessorBytes(prim.indices, TINYGLTF_TYPE_SCALAR);
    indices.resize(view.count);
    for(size_t k = 0; k < view.count; ++k)
    {
      const unsigned char* e = view.data + k * view.stride;
      if(view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
        indices[k] = *e;
      else if(view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
      {
        uint16_t i16;
        std::memcpy(&i16, e, 2);
        indices[k] = i16;
      }
      else if(view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        std::memcpy(&indices[k], e, 4);
      else
        fail("mesh '" + meshName + "' has indices of an invalid component type");
      if(indices[k] >= vertexCount)
        fail("mesh '" + meshName + "' has an index out of range (" + std::to_string(indices[k]) + ", with " +
             std::to_string(vertexCount) + " vertices)");
    }
    return indices;
  }

  void addPrimitive(const tinygltf::Primitive& prim, const Matrix& world, const std::string& meshName)
  {
    const int mode = primitiveMode(prim);
    if(!hasSurface(mode))
    {
      // Points and lines have no surface to trace.
      scene.warnings.push_back("skipping a primitive of mesh '" + meshName + "': mode " + std::to_string(mode) +
                               " is not triangles");
      return;
    }
    const AccessorView positions = accessorBytes(prim.attributes.at("POSITION"), TINYGLTF_TYPE_VEC3);
    TriangleMesh&      mesh      = scene.mesh;
    const uint32_t     base      = uint32_t(mesh.positions.size());  // below kMaxSceneVertices
    for(size_t v = 0; v < positions.count; ++v)
    {
      float p[3];
      std::memcpy(p, positions.data + v * positions.stride, sizeof(p));
      Vec3 w;
      for(int row = 0; row < 3; ++row)
        w[size_t(row)] = float(world[size_t(row)] * p[0] + world[size_t(4 + row)] * p[1] +
                               world[size_t(8 + row)] * p[2] + world[size_t(12 + row)]);
      if(!std::isfinite(w[0]) || !std::isfinite(w[1]) || !std::isfinite(w[2]))
        fail("mesh '" + meshName + "' has a non-finite vertex position");
      mesh.positions.push_back(w);
    }
    const std::vector<uint32_t> indices = readIndices(prim, positions.count, meshName);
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

  // Every node's parent, refusing a node with two (glTF 2.0: the hierarchy is
  // a set of disjoint trees), so that no walk from a root can repeat a node.
  std::vector<int> parents() const
  {
    std::vector<int> parent(model.nodes.size(), -1);
    for(size_t n = 0; n < model.nodes.size(); ++n)
      for(int child : model.nodes[n].children)
      {
        if(child < 0 || size_t(child) >= model.nodes.size())
          fail("node " + std::to_string(n) + " has a child " + std::to_string(child) + " out of range");
        if(parent[size_t(child)] != -1)
          fail("node " + std::to_string(child) + " has two parents (nodes " + std::to_string(parent[size_t(child)]) +
               " and " + std::to_string(n) + ")");
        parent[size_t(child)] = int(n);
      }
    return parent;
  }

  void addCamera(const tinygltf::Node& node, const Matrix& world)
  {
    if(model.cameras[size_t(node.camera)].type != "perspective")
      return;
    // glTF cameras look down -z with +y up, in the node's frame: the point
    // one unit ahead of the eye is the target.
    Camera c;
    for(int row = 0; row < 3; ++row)
    {
      c.position[size_t(row)] = float(world[size_t(12 + row)]);
      c.target[size_t(row)]   = float(world[size_t(12 + row)] - world[size_t(8 + row)]);
      c.up[size_t(row)]       = float(world[size_t(4 + row)]);
    }
    c.yfov = float(model.cameras[size_t(node.camera)].perspective.yfov);
    scene.cameras.push_back(c);
  }

  // The scene's nodes in depth-first pre-order (a node, then its children in
  // order), with an explicit stack: any depth, no recursion. Cameras are
  // added on the way; meshes are returned as instances.
  std::vector<Instance> walk(const tinygltf::Scene& root, size_t sceneIndex)
  {
    const std::vector<int> parent = parents();
    std::vector<bool>      isRoot(model.nodes.size(), false);
    std::vector<Instance>  stack, instances;
    for(auto it = root.nodes.rbegin(); it != root.nodes.rend(); ++it)
    {
      const std::string name = "node " + std::to_string(*it) + " of scene " + std::to_string(sceneIndex);
      if(*it < 0 || size_t(*it) >= model.nodes.size())
        fail(name + " is out of range");
      if(parent[size_t(*it)] != -1)
        fail(name + " is a root but the child of node " + std::to_string(parent[size_t(*it)]));
      if(isRoot[size_t(*it)])
        fail(name + " is listed twice");
      isRoot[size_t(*it)] = true;
      stack.push_back({*it, -1, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}});
    }
    while(!stack.empty())
    {
      Instance top = stack.back();
      stack.pop_back();
      const tinygltf::Node& node = model.nodes[size_t(top.node)];
      top.world                  = multiply(top.world, nodeMatrix(node));
      const std::string name     = "node " + std::to_string(top.node);
      checkOptionalIndex(node.camera, model.cameras.size(), name + ": camera");
      checkOptionalIndex(node.mesh, model.meshes.size(), name + ": mesh");
      if(node.camera >= 0)
        addCamera(node, top.world);
      if(node.mesh >= 0)
        instances.push_back({top.node, node.mesh, top.world});
      for(auto it = node.children.rbegin(); it != node.children.rend(); ++it)
        stack.push_back({*it, -1, top.world});
    }
    return instances;
  }

  // The instanced scene's size against gltf_limits.hpp, before allocating.
  void checkBudget(const std::vector<Instance>& instances) const
  {
    uint64_t vertices = 0, triangles = 0;
    for(const Instance& instance : instances)
    {
      const tinygltf::Mesh& m = model.meshes[size_t(instance.mesh)];
      for(const tinygltf::Primitive& prim : m.primitives)
      {
        const PrimitiveSize size = primitiveSize(prim, m.name);
        if(size.triangles > kMaxSceneTriangles - triangles)
          fail("the scene, with every mesh instance, has more than " + std::to_string(kMaxSceneTriangles) +
               " triangles (the loader's limit)");
        if(size.vertices > kMaxSceneVertices - vertices)
          fail("the scene, with every mesh instance, has more than " + std::to_string(kMaxSceneVertices) +
               " vertices (the loader's limit)");
        triangles += size.triangles, vertices += size.vertices;
      }
    }
  }

  void load()
  {
    for(const std::string& extension : model.extensionsRequired)
      if(!ignorableExtension(extension))
        fail("requires the extension " + extension + ", which is not supported");
    checkOptionalIndex(model.defaultScene, model.scenes.size(), "the default scene");
    std::vector<Instance> instances;
    if(!model.scenes.empty())
    {
      const size_t root = model.defaultScene >= 0 ? size_t(model.defaultScene) : 0;
      instances         = walk(model.scenes[root], root);
    }
    else
      for(size_t m = 0; m < model.meshes.size(); ++m)
        instances.push_back({-1, int(m), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}});
    checkBudget(instances);
    for(const Instance& instance : instances)
    {
      const tinygltf::Mesh& m = model.meshes[size_t(instance.mesh)];
      for(const tinygltf::Primitive& prim : m.primitives)
        addPrimitive(prim, instance.world, m.name);
    }
  }
};

// tinygltf's first line of error, without nlohmann's "[json.exception...] "
// tag, and with tinygltf's "File read error : PATH : REASON" (a file the
// glTF names) said as "cannot read PATH: REASON".
std::string firstLine(const std::string& loadError)
{
  std::string line = loadError.substr(0, loadError.find('\n'));
  if(line.rfind("[json.exception.", 0) == 0 && line.find("] ") != std::string::npos)
    line = line.substr(line.find("] ") + 2);
  const std::string readError = "File read error : ";
  if(const size_t reason = line.find(" : ", readError.size());
     line.rfind(readError, 0) == 0 && reason != std::string::npos)
    line = "cannot read " + line.substr(readError.size(), reason - readError.size()) + ": " + line.substr(reason + 3);
  return line.empty() ? "not a valid glTF file" : line;
}

GltfScene loadChecked(const std::string& path)
{
  namespace fs = std::filesystem;
  GltfBytes file;
  try
  {
    file = readGltfFile(path);
  }
  catch(const std::runtime_error& e)
  {
    fail(e.what());  // gltf_file.cpp's own reasons
  }
  tinygltf::Model       model;
  tinygltf::TinyGLTF    loader;
  std::string           warning, loadError;
  tinygltf::FsCallbacks callbacks{&fileExistsWithoutOpening, &tinygltf::ExpandFilePath, &readFileInsideFolder,
                                  &tinygltf::WriteWholeFile, nullptr};
  t_allowedFolder         = fs::absolute(fs::path(path)).parent_path();
  const std::string base  = t_allowedFolder.string();
  const unsigned    bytes = unsigned(file.bytes.size());  // below kMaxGltfFileBytes
  loader.SetFsCallbacks(callbacks);
  const bool ok = file.binary
                      ? loader.LoadBinaryFromMemory(&model, &loadError, &warning, file.bytes.data(), bytes, base)
                      : loader.LoadASCIIFromString(&model, &loadError, &warning,
                                                   reinterpret_cast<const char*>(file.bytes.data()), bytes, base);
  if(!ok)
    fail(firstLine(loadError));
  GltfScene scene;
  Loader{model, scene}.load();
  return scene;
}

}  // namespace

GltfScene loadGltf(const std::string& path)
{
  // Every failure is one line that starts with the path; the text of an
  // exception from tinygltf or the standard library is replaced by what it means.
  try
  {
    return loadChecked(path);
  }
  catch(const GltfError& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
  catch(const std::bad_alloc&)
  {
    throw std::runtime_error(path + ": not enough memory to load it");
  }
  catch(const std::length_error&)
  {
    throw std::runtime_error(path + ": a size in the file is too large to load");
  }
  catch(const std::exception&)
  {
    throw std::runtime_error(path + ": not a valid glTF file (the parser failed on it)");
  }
}

}  // namespace clusterlab
