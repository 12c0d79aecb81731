#include "report/plots.hpp"

#include "base/metric_catalogue.hpp"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;

// Debian's interpreter: the one python3-matplotlib installs for (a python3
// earlier on PATH may be another build without it).
constexpr const char* kPython = "/usr/bin/python3";

// Runs `arguments` (no shell: a folder name cannot inject anything) and
// returns its exit code, -1 when it could not run or ended by a signal.
int runProgram(const std::vector<std::string>& arguments, bool quiet)
{
  std::vector<char*> argv;
  for(const std::string& a : arguments)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t child = fork();
  if(child < 0)
    return -1;
  if(child == 0)
  {
    if(quiet)
      std::freopen("/dev/null", "w", stderr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while(waitpid(child, &status, 0) < 0)
    if(errno != EINTR)
      return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string plotScriptPath()
{
  std::error_code ec;
  const fs::path  self = fs::read_symlink("/proc/self/exe", ec);
  if(!ec && fs::is_regular_file(self.parent_path() / "plot_sweep.py"))
    return (self.parent_path() / "plot_sweep.py").string();
#ifdef CLUSTERLAB_SOURCE_DIR
  const fs::path source = fs::path(CLUSTERLAB_SOURCE_DIR) / "scripts" / "plot_sweep.py";
  if(fs::is_regular_file(source))
    return source.string();
#endif
  return "";
}

std::string drawSweepPlots(const std::string& folder, const std::string& metric)
{
  const std::string script = plotScriptPath();
  if(script.empty())
    return "pictures skipped: scripts/plot_sweep.py not found";
  try
  {
    writeMetricCatalogue(folder);  // the labels and directions the script draws with
  }
  catch(const std::runtime_error& e)
  {
    return std::string("pictures skipped: ") + e.what();
  }
  if(access(kPython, X_OK) != 0 || runProgram({kPython, "-c", "import matplotlib"}, true) != 0)
    return std::string("pictures skipped: ") + kPython + " with matplotlib is missing (Debian's python3-matplotlib)";
  const int code = runProgram({kPython, script, folder, "--metric", metric, "--quiet"}, false);
  if(code == 4)  // an output could not be written: the folder is not complete
    throw std::runtime_error(folder + ": plot_sweep.py could not write its pictures (its line above says which)");
  if(code != 0)
    return "pictures skipped: plot_sweep.py failed (exit code " + std::to_string(code) + ")";
  return "";
}

}  // namespace clusterlab
