// A scratch folder for the harness's tests, apart from test_support.hpp so
// that the glTF loader's tests build without the harness (and Embree).
#pragma once

#include <filesystem>
#include <string>
#include <unistd.h>

namespace clusterlab::test {

// A path in this process's own scratch folder (its parent exists).
inline std::filesystem::path scratch(const std::string& name)
{
  namespace fs     = std::filesystem;
  const fs::path p = fs::temp_directory_path() / ("clusterlab_test_" + std::to_string(::getpid())) / name;
  fs::create_directories(p.parent_path());
  return p;
}

}  // namespace clusterlab::test
