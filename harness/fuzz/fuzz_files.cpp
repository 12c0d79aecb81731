#include "fuzz_files.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace clusterlab::fuzz {
namespace {

struct Folder
{
  std::filesystem::path path;
  Folder()
  {
    std::string pattern = (std::filesystem::temp_directory_path() / "clusterlab-fuzz-XXXXXX").string();
    if(mkdtemp(pattern.data()) == nullptr)
    {
      std::perror("clusterlab fuzz: cannot make a temporary folder");
      std::abort();
    }
    path = pattern;
  }
  ~Folder()
  {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

const std::filesystem::path& fuzzFolder()
{
  static const Folder folder;
  return folder.path;
}

std::string writeFuzzFile(const std::string& name, const uint8_t* data, size_t size)
{
  const std::filesystem::path path = fuzzFolder() / name;
  std::ofstream               out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  out.close();
  require(bool(out), "the fuzz input could be written to a file");
  return path.string();
}

void require(bool condition, const char* what)
{
  if(!condition)
  {
    std::fprintf(stderr, "clusterlab fuzz: guarantee broken: %s\n", what);
    std::abort();
  }
}

void requireClearMessage(const std::string& message, const std::string& path, const uint8_t* input, size_t size)
{
  const std::string_view quoted(reinterpret_cast<const char*>(input), size);
  bool                   clear =
      message.rfind(path + ": ", 0) == 0 && message.size() > path.size() + 2 && message.find('\n') == std::string::npos;
  for(const char* raw : {"std::", "vector::", "basic_string", "_M_"})
    clear = clear && (message.find(raw) == std::string::npos || quoted.find(raw) != std::string_view::npos);
  if(!clear)
    std::fprintf(stderr, "clusterlab fuzz: unclear message: %s\n", message.c_str());
  require(clear, "a failure is one line that starts with the path");
}

void requireClearLineMessage(const std::string& message, const std::string& path, const uint8_t* input, size_t size)
{
  // "PATH:12: reason" is checked as "PATH: reason".
  size_t digits = path.size() + 1;
  while(message.rfind(path + ":", 0) == 0 && digits < message.size() && message[digits] >= '0' &&
        message[digits] <= '9')
    ++digits;
  const bool numbered = digits > path.size() + 1 && digits < message.size() && message[digits] == ':';
  requireClearMessage(numbered ? path + ":" + message.substr(digits + 1) : message, path, input, size);
}

}  // namespace clusterlab::fuzz
