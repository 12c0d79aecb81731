#include "cli/terminal.hpp"

#include "base/interrupt.hpp"
#include "base/progress.hpp"

#include <cstdio>
#include <exception>
#include <unistd.h>

namespace clusterlab {

std::string joinedCommandLine(int argc, char** argv)
{
  std::string line;
  for(int i = 0; i < argc; ++i)
  {
    if(i > 0)
      line += ' ';
    line += argv[i];
  }
  return line;
}

void showProgressOnTerminal()
{
  if(isatty(STDERR_FILENO) == 0)
    return;
  setProgressSink([](const std::string& line) {
    // \r and "erase to the end of the line": the next message replaces this one.
    if(line.empty())
      std::fprintf(stderr, "\r\033[K");
    else
      std::fprintf(stderr, "\r\033[K  %s", line.c_str());
    std::fflush(stderr);
  });
}

int exitCodeOf(const std::function<std::string()>& command)
{
  try
  {
    const std::string folder = command();
    std::printf("results: %s\n", folder.c_str());
    return 0;
  }
  catch(const Interrupted& e)
  {
    std::fprintf(stderr, "clusterlab: %s\n", e.what());
    return 128 + e.signal();
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "clusterlab: %s\n", e.what());
    return 1;
  }
}

}  // namespace clusterlab
