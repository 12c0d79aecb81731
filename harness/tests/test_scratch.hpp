// A scratch folder for the harness's tests, apart from test_support.hpp so
// that the glTF loader's tests build without the harness (and Embree).
#pragma once

#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace clusterlab::test {

// This process's scratch folder, /tmp/clusterlab_test_PID, removed when the
// process exits normally (ctest runs each test in a process of its own, so
// thousands of runs leave nothing behind; a crash leaves it to look at).
inline const std::filesystem::path& scratchRoot()
{
  struct Root
  {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("clusterlab_test_" + std::to_string(::getpid()));
    ~Root()
    {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Root root;
  return root.path;
}

// A path in this process's own scratch folder (its parent exists).
inline std::filesystem::path scratch(const std::string& name)
{
  const std::filesystem::path p = scratchRoot() / name;
  std::filesystem::create_directories(p.parent_path());
  return p;
}

}  // namespace clusterlab::test
