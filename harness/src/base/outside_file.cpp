#include "base/outside_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace clusterlab {
namespace {

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& reason)
{
  throw std::runtime_error(path.string() + ": " + reason);
}

std::string sizeText(uint64_t bytes)
{
  if(bytes >= (uint64_t(1) << 30))
    return std::to_string(bytes >> 30) + " GiB";
  if(bytes >= (uint64_t(1) << 20))
    return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// What stat(2) says is at `path`, refused unless it is a regular file.
void checkKind(const std::filesystem::path& path, const struct stat& s)
{
  if(S_ISDIR(s.st_mode))
    refuse(path, "is a folder, not a file");
  if(S_ISFIFO(s.st_mode))
    refuse(path, "is a FIFO (named pipe), not a regular file");
  if(S_ISCHR(s.st_mode) || S_ISBLK(s.st_mode))
    refuse(path, "is a device, not a regular file");
  if(!S_ISREG(s.st_mode))
    refuse(path, "is not a regular file");
}

void checkSize(const std::filesystem::path& path, uint64_t size, uint64_t maxBytes)
{
  if(size > maxBytes)
    refuse(path, "is " + sizeText(size) + ", more than the " + sizeText(maxBytes) +
                     " the harness reads of such a file (it writes far smaller ones)");
}

// An open descriptor, closed on every way out.
struct Descriptor
{
  int fd = -1;
  ~Descriptor()
  {
    if(fd >= 0)
      ::close(fd);
  }
};

std::optional<std::string> read(const std::filesystem::path& path, uint64_t maxBytes, bool mayBeAbsent)
{
  struct stat before
  {
  };
  if(::stat(path.c_str(), &before) != 0)
  {
    const int   error = errno;
    struct stat link
    {
    };
    if(error == ENOENT && mayBeAbsent && ::lstat(path.c_str(), &link) != 0)
      return std::nullopt;
    refuse(path, error == ENOENT ? std::string("no such file")
                                 : "cannot be read (" + std::string(std::strerror(error)) + ")");
  }
  checkKind(path, before);
  checkSize(path, uint64_t(before.st_size), maxBytes);
  Descriptor file;
  file.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if(file.fd < 0)
    refuse(path, "cannot be opened (" + std::string(std::strerror(errno)) + ")");
  struct stat opened
  {
  };
  if(::fstat(file.fd, &opened) != 0)
    refuse(path, "cannot be read (" + std::string(std::strerror(errno)) + ")");
  checkKind(path, opened);  // another file may have been put there since the stat
  checkSize(path, uint64_t(opened.st_size), maxBytes);
  // Read to the end, but never much past the limit: the file may grow meanwhile.
  std::string bytes(size_t(opened.st_size) + 1, '\0');
  size_t      done = 0;
  for(;;)
  {
    if(done == bytes.size())
      bytes.resize(bytes.size() + 65536);
    const ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if(n < 0 && errno == EINTR)
      continue;
    if(n < 0)
      refuse(path, "cannot be read (" + std::string(std::strerror(errno)) + ")");
    if(n == 0)
      break;
    done += size_t(n);
    checkSize(path, done, maxBytes);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace

std::string readOutsideFile(const std::filesystem::path& path, uint64_t maxBytes)
{
  return *read(path, maxBytes, false);
}

std::optional<std::string> readOutsideFileIfPresent(const std::filesystem::path& path, uint64_t maxBytes)
{
  return read(path, maxBytes, true);
}

uint64_t checkOutsideFile(const std::filesystem::path& path, uint64_t maxBytes)
{
  struct stat s
  {
  };
  if(::stat(path.c_str(), &s) != 0)
    refuse(path, errno == ENOENT ? std::string("no such file")
                                 : "cannot be read (" + std::string(std::strerror(errno)) + ")");
  checkKind(path, s);
  checkSize(path, uint64_t(s.st_size), maxBytes);
  return uint64_t(s.st_size);
}

}  // namespace clusterlab
