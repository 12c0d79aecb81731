#include "measure/options_check.hpp"

#include "base/build_features.hpp"
#include "cluster/clu_file.hpp"
#include "scene/scene_lookup.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;

// Throws "OPTION must be LO to HI (got VALUE)" unless lo <= value <= hi;
// NaN is outside every range.
template <class T> void requireRange(const char* option, T value, T lo, T hi)
{
  if(value >= lo && value <= hi)
    return;
  std::ostringstream message;
  message << option << " must be " << lo << " to " << hi << " (got " << value << ")";
  throw std::runtime_error(message.str());
}

template <class T> void requireAtLeast(const char* option, T value, T lo)
{
  if(value >= lo)
    return;
  std::ostringstream message;
  message << option << " must be at least " << lo << " (got " << value << ")";
  throw std::runtime_error(message.str());
}

// Embree's configuration syntax: KEY=VALUE tokens apart by commas or spaces.
// The thread count is --threads's (the run records it), so the string may
// not set it.
void checkEmbreeConfig(const std::string& config)
{
  if(config.size() > limits::kMaxEmbreeConfig)
    throw std::runtime_error("--embree-config is longer than " + std::to_string(limits::kMaxEmbreeConfig) +
                             " characters");
  std::string token;
  for(size_t k = 0; k <= config.size(); ++k)
  {
    const char c = k < config.size() ? config[k] : ',';
    if(c != ',' && c != ' ')
    {
      if(!std::isprint(static_cast<unsigned char>(c)))
        throw std::runtime_error("--embree-config holds a control character");
      token += c;
      continue;
    }
    const size_t equals = token.find('=');
    if(!token.empty() && (equals == 0 || equals == std::string::npos))
      throw std::runtime_error("--embree-config: '" + token + "' is not KEY=VALUE");
    if(token.substr(0, equals) == "threads")
      throw std::runtime_error("--embree-config may not set threads (use --threads)");
    token.clear();
  }
}

std::string gigabytes(uint64_t bytes)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f GB", double(bytes) / 1e9);
  return text;
}

// The export folder, when it exists already, must take files.
void checkExportFolder(const std::string& folder)
{
  std::error_code ec;
  if(folder.empty() || !fs::exists(folder, ec))
    return;
  if(!fs::is_directory(folder, ec))
    throw std::runtime_error("--export-clusters " + folder + ": exists and is not a folder");
  if(::access(folder.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error("--export-clusters " + folder + ": the folder is not writable");
}

// The views a run will trace, as far as the options tell (a glTF file's own
// cameras are known once it is loaded).
uint64_t viewCount(const RunOptions& options)
{
  return options.cameras.empty() ? options.views : options.cameras.size();
}

bool isNameCharacter(char c)
{
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
}

// A clustering's name becomes file names (NAME_clusters.png, NAME.clu) and
// a method in compare: short, plain, and not a built-in method's.
void checkClusteringName(const std::string& name, const std::string& what)
{
  if(name.empty() || name.size() > 64 || !std::all_of(name.begin(), name.end(), isNameCharacter) || name[0] == '.')
    throw std::runtime_error(what + ": a name is 1 to 64 letters, digits, '_', '-' or '.', not starting with '.'");
  const ClusteringMethod* method = findMethod(name);
  if(method != nullptr && !method->readsClusters)
    throw std::runtime_error(what + ": '" + name + "' is a method's name (" + listedMethodNames() + ")");
}

}  // namespace

NamedClusters parseNamedClusters(const std::string& text)
{
  const size_t equals = text.find('=');
  if(equals != std::string::npos && equals > 0 &&
     std::all_of(text.begin(), text.begin() + ptrdiff_t(equals), isNameCharacter))
    return {text.substr(0, equals), text.substr(equals + 1)};
  return {"file", text};
}

uint64_t estimatedRunBytes(uint64_t triangles, const RunOptions& options)
{
  const TraceSettings& t        = options.trace;
  const uint64_t       pixels   = uint64_t(t.width) * t.height;
  const uint64_t       pictures = options.images ? memory::kBytesPerPictureCell * options.methods.size() : 0;
  return triangles * memory::kBytesPerTriangle +
         pixels * (memory::kBytesPerPixel +
                   viewCount(options) *
                       (memory::kBytesPerPixelView + memory::kBytesPerAoSample * uint64_t(t.aoSamples) + pictures));
}

uint64_t physicalMemoryBytes()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? uint64_t(pages) * uint64_t(pageSize) : 0;
}

void checkMemoryEstimate(uint64_t triangles, const RunOptions& options, uint64_t physicalBytes)
{
  const uint64_t bytes = estimatedRunBytes(triangles, options);
  if(options.ignoreMemoryEstimate || physicalBytes == 0 || bytes <= physicalBytes)
    return;
  const TraceSettings& t = options.trace;
  throw std::runtime_error("the run needs about " + gigabytes(bytes) + " (" + std::to_string(triangles) +
                           " triangles, " + std::to_string(t.width) + "x" + std::to_string(t.height) + " pixels, " +
                           std::to_string(t.aoSamples) + " AO samples, " + std::to_string(viewCount(options)) +
                           " view(s)), more than this machine's " + gigabytes(physicalBytes) +
                           " of memory; --ignore-memory-estimate runs it anyway");
}

CheckedOptions validateOptions(const RunOptions& options)
{
  CheckedOptions                        checked;
  std::vector<const ClusteringMethod*>& methods = checked.methods;
  for(const std::string& name : options.methods)
  {
    const ClusteringMethod* method = findMethod(name);
    if(method == nullptr || method->readsClusters)
      throw std::runtime_error("unknown method '" + name + "' (" + listedMethodNames() + ")");
    if(std::find(methods.begin(), methods.end(), method) != methods.end())
      throw std::runtime_error("--method lists '" + name + "' twice");
    methods.push_back(method);
  }
  for(size_t k = 0; k < options.clusterFiles.size(); ++k)
  {
    const NamedClusters& file = options.clusterFiles[k];
    const std::string    what = "--clusters " + file.name + "=" + file.path;
    checkClusteringName(file.name, what);
    for(size_t j = 0; j < k; ++j)
      if(options.clusterFiles[j].name == file.name)
        throw std::runtime_error(what + ": the name '" + file.name + "' is given twice");
    std::error_code ec;
    if(!fs::exists(fs::symlink_status(file.path, ec)))
      throw std::runtime_error(what + ": no file named '" + file.path + "'");
    checkCluFile(file.path);  // a FIFO, a device, a folder or a symlink loop is refused by name
    methods.push_back(findMethod("file"));
  }
  if(options.trianglesGiven && !isBuiltinScene(options.scene))
    checked.warnings.push_back("--triangles applies to built-in scenes only; " + options.scene + " has its own");
  if(methods.empty())
    throw std::runtime_error("--method lists no method");

  // Every number, for the command line and library callers alike (the
  // command line does not check them itself).
  const ClusterSettings& c = options.cluster;
  const TraceSettings&   t = options.trace;
  using namespace limits;
  requireRange("--triangles", options.triangles, kMinTriangles, kMaxTriangles);
  requireAtLeast("--min-size", c.minSize, 1u);
  requireAtLeast("--max-size", c.maxSize, 1u);
  if(c.minSize > c.maxSize)
    throw std::runtime_error("--min-size must not exceed --max-size");
  requireRange("--underfill", c.underfill, 0.0f, kMaxCostWeight);
  requireRange("--overlap", c.overlap, 0.0f, kMaxCostWeight);
  requireRange("--underfill-vertices", c.underfillVertices, 0.0f, kMaxCostWeight);
  if(c.maxVertices != 0 && c.maxVertices < 3)
    throw std::runtime_error("--max-vertices must be 0 (no limit) or at least 3, a triangle's vertices");
  requireRange("--width", t.width, 1u, kMaxImageSide);
  requireRange("--height", t.height, 1u, kMaxImageSide);
  requireRange("--views", options.views, 1u, kMaxViews);
  if(!options.cameras.empty() && options.viewsGiven)
    throw std::runtime_error("--camera and --views exclude each other: --camera gives the views");
  if(options.cameras.size() > kMaxCameras)
    throw std::runtime_error("--camera is given " + std::to_string(options.cameras.size()) + " times, at most " +
                             std::to_string(kMaxCameras));
  requireRange("--ao-samples", t.aoSamples, 0u, kMaxAoSamples);
  requireRange("--repeat", options.repeats, 1u, kMaxRepeats);
  requireRange("--repeat-until", options.repeatUntil, 0.0, 1.0);
  requireRange("--max-repeats", options.maxRepeats, 1u, kMaxRepeats);
  requireRange("--repeat-seconds", options.repeatSeconds, 0.0, kMaxRepeatSeconds);
  if(options.repeatUntil > 0 && options.maxRepeats < options.repeats)
    throw std::runtime_error("--max-repeats " + std::to_string(options.maxRepeats) + " is below --repeat " +
                             std::to_string(options.repeats) + ": the cap cannot be under the repeats always made");
  if(t.packets != 1 && t.packets != 4 && t.packets != 8 && t.packets != 16)
    throw std::runtime_error("--packets must be 1, 4, 8 or 16 (got " + std::to_string(t.packets) + ")");
  requireRange("--ao-distance", t.aoDistance, 0.0f, kMaxAoDistance);
  requireRange("--threads", t.threads, 0, kMaxThreads);
  if(!options.pinCpus.empty() && size_t(t.threads) > options.pinCpus.size())
    checked.warnings.push_back("--threads " + std::to_string(t.threads) + " on " +
                               std::to_string(options.pinCpus.size()) +
                               " pinned CPU(s): threads will take turns on them, and the times show it");
  checkEmbreeConfig(options.embreeConfig);
  for(const ClusteringMethod* method : methods)
    if(const std::string reason = cannotHonour(*method, c); !reason.empty())
      throw std::runtime_error(reason);
  checkExportFolder(options.exportClusters);
  if(isBuiltinScene(options.scene))
    checkMemoryEstimate(options.triangles, options, physicalMemoryBytes());
  // Last: every other mistake in the options is worth fixing first.
  if(options.images && !kImagesBuilt)
    throw std::runtime_error(kImagesNotBuilt);
  return checked;
}

}  // namespace clusterlab
