// clusterlab._native: the Python module's C++ half (pybind11). It checks
// every array it is given (dtype, shape, layout, index range) and raises
// TypeError or ValueError naming the argument, reads the arrays in place
// (no copy for the documented dtypes), releases the GIL while clusterlib
// runs, and hands the results to numpy without a copy. clusterlab/__init__.py
// is the documented surface; these functions are its implementation.
#include "cluster/clusterlib_clustering.hpp"
#include "cluster/clusterlib_input.hpp"
#include "scene/scene_lookup.hpp"

#include <nvcluster/nvcluster.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <tbb/task_arena.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
using namespace clusterlab;

namespace {

// `value` as a numpy array, or TypeError naming the argument: lists and
// other sequences are not converted, so no copy is ever made silently.
py::array arrayArgument(const py::object& value, const char* name)
{
  if(!py::isinstance<py::array>(value))
    throw py::type_error(std::string(name) + " must be a numpy array, not " +
                         std::string(py::str(value.get_type().attr("__name__"))));
  return py::reinterpret_borrow<py::array>(value);
}

std::string shapeText(const py::array& a)
{
  std::string text = "(";
  for(py::ssize_t k = 0; k < a.ndim(); ++k)
    text += (k ? ", " : "") + std::to_string(a.shape(k));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

// `a` as a C-contiguous float32 array of shape (n, columns), without a copy.
// Other float dtypes are refused, not rounded: clusterlib works in float32,
// and a silent rounding would cluster other numbers than the caller's.
const float* floatRows(const py::array& a, const char* name, py::ssize_t columns, size_t& rows)
{
  if(!a.dtype().is(py::dtype::of<float>()))
    throw py::type_error(std::string(name) + " must be a float32 array, not " + std::string(py::str(a.dtype())) +
                         " (convert with .astype(numpy.float32))");
  const bool flatRows = a.ndim() == 2 && a.shape(1) == columns;
  if(!flatRows)
    throw py::value_error(std::string(name) + " must have shape (n, " + std::to_string(columns) + "), not " +
                          shapeText(a));
  if(!(a.flags() & py::array::c_style))
    throw py::value_error(std::string(name) + " must be C-contiguous (pass numpy.ascontiguousarray(" + name + "))");
  rows = size_t(a.shape(0));
  return static_cast<const float*>(a.data());
}

// The triangles as 3 uint32 per row: a C-contiguous uint32 array is read in
// place; any other integer dtype is converted, each value checked.
std::span<const uint32_t> triangleIndices(const py::array& a, size_t vertexCount, std::vector<uint32_t>& converted)
{
  const char kind = a.dtype().kind();
  if(kind != 'i' && kind != 'u')
    throw py::type_error("triangles must be an integer array, not " + std::string(py::str(a.dtype())));
  if(a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error("triangles must have shape (m, 3), not " + shapeText(a));
  const size_t    count  = size_t(a.shape(0)) * 3;
  const uint32_t* values = nullptr;
  if(a.dtype().is(py::dtype::of<uint32_t>()) && (a.flags() & py::array::c_style))
    values = static_cast<const uint32_t*>(a.data());
  else
  {
    // int64 holds every value of the other integer dtypes but uint64's top
    // half, which the range check below refuses anyway.
    const auto wide = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
    if(!wide)
      throw py::type_error("triangles: cannot read " + std::string(py::str(a.dtype())) + " as integers");
    if(kind == 'u' && a.dtype().itemsize() == 8)
    {
      const auto raw = py::array_t<uint64_t, py::array::c_style>::ensure(a);
      for(size_t k = 0; k < count; ++k)
        if(raw.data()[k] > uint64_t(std::numeric_limits<uint32_t>::max()))
          throw py::value_error("triangles[" + std::to_string(k / 3) + "] names vertex " +
                                std::to_string(raw.data()[k]) + ", but positions has " + std::to_string(vertexCount) +
                                " vertices");
    }
    converted.resize(count);
    for(size_t k = 0; k < count; ++k)
    {
      const int64_t v = wide.data()[k];
      if(v < 0 || v > int64_t(std::numeric_limits<uint32_t>::max()))
        throw py::value_error("triangles[" + std::to_string(k / 3) + "] names vertex " + std::to_string(v) +
                              ", but positions has " + std::to_string(vertexCount) + " vertices");
      converted[k] = uint32_t(v);
    }
    values = converted.data();
  }
  for(size_t k = 0; k < count; ++k)
    if(values[k] >= vertexCount)
      throw py::value_error("triangles[" + std::to_string(k / 3) + "] names vertex " + std::to_string(values[k]) +
                            ", but positions has " + std::to_string(vertexCount) + " vertices");
  return {values, count};
}

void checkCount(size_t count, const char* what)
{
  if(count > size_t(std::numeric_limits<uint32_t>::max()))
    throw py::value_error(std::string(what) + ": " + std::to_string(count) + " is more than clusterlib's 2^32 - 1");
}

uint32_t toCount(int64_t value, const char* name)
{
  if(value < 0 || value > int64_t(std::numeric_limits<uint32_t>::max()))
    throw py::value_error(std::string(name) + " must be in [0, 2^32 - 1], not " + std::to_string(value));
  return uint32_t(value);
}

// The knobs from the keyword arguments, checked as the command checks them
// where clusterlib would not say which one is wrong.
ClusterSettings settingsOf(int64_t minSize, int64_t maxSize, float underfill, float overlap, int64_t presplit,
                           int64_t maxVertices, float underfillVertices, const std::string& adjacency)
{
  ClusterSettings s;
  s.minSize                             = toCount(minSize, "min_size");
  s.maxSize                             = toCount(maxSize, "max_size");
  s.underfill                           = underfill;
  s.overlap                             = overlap;
  s.presplit                            = toCount(presplit, "presplit");
  s.maxVertices                         = toCount(maxVertices, "max_vertices");
  s.underfillVertices                   = underfillVertices;
  const std::optional<Adjacency> parsed = parseAdjacency(adjacency);
  if(!parsed)
    throw py::value_error("adjacency must be 'none', 'edges' or 'vertices', not '" + adjacency + "'");
  s.adjacency = *parsed;
  return s;
}

// Runs `work` without the GIL, in an arena of `threads` threads (0: TBB's
// default).
template <class Work> Clustering runReleased(int64_t threads, const Work& work)
{
  if(threads < 0 || threads > 4096)
    throw py::value_error("threads must be 0 (all) or a count up to 4096, not " + std::to_string(threads));
  Clustering clustering;
  {
    py::gil_scoped_release released;
    if(threads == 0)
      clustering = work();
    else
    {
      tbb::task_arena arena{int(threads)};
      arena.execute([&] { clustering = work(); });
    }
  }
  return clustering;
}

// A vector handed to numpy without a copy: the array owns it through a
// capsule. Element is Scalar or a plain row of Scalars (std::array<float, 3>,
// nvcluster_Range), laid out as `columns` Scalars; the array's shape is
// (rows, columns), or (rows,) for one column.
template <class Scalar, class Element> py::array_t<Scalar> toNumpy(std::vector<Element>&& values)
{
  static_assert(sizeof(Element) % sizeof(Scalar) == 0 && alignof(Element) == alignof(Scalar));
  constexpr py::ssize_t columns = sizeof(Element) / sizeof(Scalar);
  auto*                 owned   = new std::vector<Element>(std::move(values));
  const py::capsule     owner(owned, [](void* p) { delete static_cast<std::vector<Element>*>(p); });
  const py::ssize_t     rows = py::ssize_t(owned->size());
  const auto*           data = reinterpret_cast<const Scalar*>(owned->data());
  if constexpr(columns == 1)
    return py::array_t<Scalar>({rows}, data, owner);
  else
    return py::array_t<Scalar>({rows, columns}, data, owner);
}

py::tuple toArrays(Clustering&& clustering)
{
  return py::make_tuple(toNumpy<uint32_t>(std::move(clustering.ranges)),
                        toNumpy<uint32_t>(std::move(clustering.items)));
}

py::tuple clusterTrianglesPy(const py::object& positionsArgument, const py::object& trianglesArgument, int64_t minSize,
                             int64_t maxSize, float underfill, float overlap, int64_t presplit, int64_t maxVertices,
                             float underfillVertices, const std::string& adjacency, int64_t threads)
{
  const py::array       positions = arrayArgument(positionsArgument, "positions");
  const py::array       triangles = arrayArgument(trianglesArgument, "triangles");
  const ClusterSettings settings =
      settingsOf(minSize, maxSize, underfill, overlap, presplit, maxVertices, underfillVertices, adjacency);
  size_t       vertexCount = 0;
  const float* points      = floatRows(positions, "positions", 3, vertexCount);
  checkCount(vertexCount, "positions");
  std::vector<uint32_t>           converted;
  const std::span<const uint32_t> indices = triangleIndices(triangles, vertexCount, converted);
  checkCount(indices.size() / 3, "triangles");
  return toArrays(runReleased(threads, [&] {
    const ClusterItems items = triangleItems({points, vertexCount * 3}, indices);
    return clusterTriangles(items, indices, uint32_t(vertexCount), settings, threads != 1);
  }));
}

py::tuple clusterBoxesPy(const py::object& boxesArgument, const py::object& centroidsArgument, int64_t minSize,
                         int64_t maxSize, float underfill, float overlap, int64_t presplit, int64_t threads)
{
  const py::array       boxes     = arrayArgument(boxesArgument, "boxes");
  const py::array       centroids = arrayArgument(centroidsArgument, "centroids");
  const ClusterSettings settings  = settingsOf(minSize, maxSize, underfill, overlap, presplit, 0, 0.0f, "none");
  if(boxes.ndim() == 3 && !(boxes.shape(1) == 2 && boxes.shape(2) == 3))
    throw py::value_error("boxes must have shape (n, 2, 3) or (n, 6), not " + shapeText(boxes));
  const py::array flatBoxes =
      boxes.ndim() == 3 ? py::array(boxes.attr("reshape")(boxes.shape(0), 6)) : boxes;  // a view when contiguous
  size_t       boxCount = 0, centroidCount = 0;
  const float* b = floatRows(flatBoxes, "boxes", 6, boxCount);
  const float* c = floatRows(centroids, "centroids", 3, centroidCount);
  if(boxCount != centroidCount)
    throw py::value_error("boxes has " + std::to_string(boxCount) + " rows but centroids " +
                          std::to_string(centroidCount));
  checkCount(boxCount, "boxes");
  static_assert(sizeof(nvcluster_AABB) == 6 * sizeof(float) && sizeof(nvcluster_Vec3f) == 3 * sizeof(float));
  nvcluster_Input input{};
  input.itemBoundingBoxes = reinterpret_cast<const nvcluster_AABB*>(b);
  input.itemCentroids     = reinterpret_cast<const nvcluster_Vec3f*>(c);
  input.itemCount         = uint32_t(boxCount);
  return toArrays(
      runReleased(threads, [&] { return clusterlibBuild(input, nvclusterConfig(settings), threads != 1); }));
}

py::tuple loadScenePy(const std::string& scene, int64_t triangles)
{
  LoadedScene loaded;
  {
    const uint32_t         budget = toCount(triangles, "triangles");
    py::gil_scoped_release released;
    loaded = loadScene(scene, budget);
  }
  return py::make_tuple(toNumpy<float>(std::move(loaded.mesh.positions)),
                        toNumpy<uint32_t>(std::move(loaded.mesh.triangles)), loaded.name);
}

}  // namespace

PYBIND11_MODULE(_native, m)
{
  m.doc() = "clusterlab's native half; use the clusterlab package.";
  static py::exception<ClusterlibError> clusterError(m, "ClusterError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if(p)
        std::rethrow_exception(p);
    }
    catch(const ClusterlibError& e)
    {
      // The exception carries the result's name, e.g. "NVCLUSTER_ERROR_NON_FINITE_INPUT".
      py::object error   = py::reinterpret_borrow<py::object>(clusterError.ptr())(e.what());
      error.attr("code") = nvclusterResultString(e.result());
      PyErr_SetObject(clusterError.ptr(), error.ptr());
    }
    catch(const py::builtin_exception& e)
    {
      e.set_error();  // TypeError and ValueError as raised above
    }
    catch(const std::runtime_error& e)
    {
      PyErr_SetString(PyExc_ValueError, e.what());  // the scene loader's one-line reasons
    }
  });
  m.def("cluster_triangles", &clusterTrianglesPy);
  m.def("cluster_boxes", &clusterBoxesPy);
  m.def("load_scene", &loadScenePy);
  m.def("clusterlib_version", [] { return nvclusterVersion(); });
}
