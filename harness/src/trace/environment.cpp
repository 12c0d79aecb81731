#include "trace/environment.hpp"

#include "build_identity.hpp"  // generated at build time (cmake/BuildIdentity.cmake)

#include "base/cpu_pin.hpp"
#include "trace/embree_device.hpp"
#include "trace/structures.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unistd.h>

namespace clusterlab {
namespace {

// Runs `body` with the process's standard output sent to a temporary file
// and returns what was written there (Embree's verbose output goes to it).
template <class Body> std::string captureStdout(const Body& body)
{
  std::fflush(stdout);
  std::FILE* file  = std::tmpfile();
  const int  saved = file ? dup(STDOUT_FILENO) : -1;
  if(saved < 0 || dup2(fileno(file), STDOUT_FILENO) < 0)
  {
    if(file)
      std::fclose(file);
    if(saved >= 0)
      close(saved);
    throw std::runtime_error("cannot capture Embree's output");
  }
  auto restore = [&] {
    std::fflush(stdout);
    dup2(saved, STDOUT_FILENO);
    close(saved);
  };
  try
  {
    body();
  }
  catch(...)
  {
    // A probe that throws (a configuration Embree refuses) must not leave
    // the process's output in the temporary file.
    restore();
    std::fclose(file);
    throw;
  }
  restore();
  std::string text;
  std::rewind(file);
  for(int c; (c = std::fgetc(file)) != EOF;)
    text += char(c);
  std::fclose(file);
  return text;
}

std::vector<std::string> words(const std::string& text)
{
  std::vector<std::string> list;
  std::istringstream       in(text);
  for(std::string w; in >> w;)
    list.push_back(w);
  return list;
}

// The best ISA of Embree's verbose device report: its "Config" section
// lists the targets the device supports ("Targets : ... (supported)") and,
// on the next line, those the library was built with ("... (compile time
// enabled)"); the last target on both lists is the one Embree uses.
std::string bestIsa(const std::string& report)
{
  const size_t config    = report.find("\n  Config");
  const size_t targets   = report.find("Targets", config == std::string::npos ? report.size() : config);
  const size_t colon     = report.find(':', targets == std::string::npos ? report.size() : targets);
  const size_t supported = report.find("(supported)", colon == std::string::npos ? report.size() : colon);
  const size_t enabled =
      report.find("(compile time enabled)", supported == std::string::npos ? report.size() : supported);
  if(enabled == std::string::npos)
    return "unknown";
  const size_t                   builtStart = supported + std::string("(supported)").size();
  const std::vector<std::string> built      = words(report.substr(builtStart, enabled - builtStart));
  std::string                    best       = "unknown";
  for(const std::string& w : words(report.substr(colon + 1, supported - colon - 1)))
    if(std::find(built.begin(), built.end(), w) != built.end())
      best = w;
  for(char& c : best)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return best;
}

// The kernel named on the first "intersector1  = " line, or "unknown".
std::string triangleKernel(const std::string& report)
{
  const std::string key = "intersector1  = ";
  const size_t      at  = report.find(key);
  if(at == std::string::npos)
    return "unknown";
  const size_t start = at + key.size();
  return report.substr(start, report.find('\n', start) - start);
}

}  // namespace

EmbreeChoice probeEmbree(const std::string& config)
{
  const std::string report = captureStdout([&] {
    // verbose last, so that the configuration's own verbose does not hide
    // the lines the probe reads.
    EmbreeDevice  device(0, config + (config.empty() ? "" : ",") + "verbose=2");
    const Vec3    corner[3]{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    TriangleMesh  triangle{{corner[0], corner[1], corner[2]}, {{0, 1, 2}}};
    FlatStructure structure(device, triangle);
  });
  return {bestIsa(report), triangleKernel(report)};
}

Environment currentEnvironment(const std::string& embreeConfig)
{
  Environment   e;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for(std::string line; std::getline(cpuinfo, line);)
    if(line.rfind("model name", 0) == 0)
    {
      e.cpu = line.substr(line.find(':') + 2);
      break;
    }
  e.hardwareThreads         = int(std::thread::hardware_concurrency());
  e.cpus                    = allowedCpus();
  e.embree                  = embreeVersion();
  const EmbreeChoice choice = probeEmbree(embreeConfig);
  e.embreeIsa               = choice.isa;
  e.embreeKernel            = choice.kernel;
#if defined(__clang__)
  e.compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
  e.compiler = "gcc " __VERSION__;
#else
  e.compiler = "unknown";
#endif
  e.gitCommit = build::kCommit;
  e.gitDirty  = build::kDirty;
  e.version   = build::kVersion;
  return e;
}

}  // namespace clusterlab
