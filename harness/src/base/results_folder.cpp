#include "base/results_folder.hpp"

#include "base/json_file.hpp"
#include "base/outside_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>
#include <vector>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;

std::string timestamp()
{
  const std::time_t now = std::time(nullptr);
  char              s[32];
  std::strftime(s, sizeof(s), "%Y%m%d-%H%M%S", std::localtime(&now));
  return s;
}

bool isEmptyFolder(const fs::path& folder)
{
  std::error_code ec;
  return fs::is_directory(folder, ec) && fs::is_empty(folder, ec) && !ec;
}

// Refuses a destination the run must not replace.
void checkDestination(const fs::path& out)
{
  std::error_code       ec;
  const fs::file_status status = fs::symlink_status(out, ec);
  if(!fs::exists(status))
    return;
  if(!fs::is_directory(status))
    throw std::runtime_error("--out " + out.string() + ": exists and is not a folder");
  if(!isEmptyFolder(out) && !isResultsFolder(out))
    throw std::runtime_error("--out " + out.string() +
                             ": a folder that is neither empty nor a clusterlab results folder (no run.json of "
                             "clusterlab); refusing to mix results into it");
}

// Whether `name` is ".NAME.WHAT-XXXXXX" as makeSiblingFolder makes it, WHAT
// one of tmp, old and merge. (std::regex would do it in a line, but GCC 12
// warns inside its headers under the sanitizers.)
bool isSiblingFolderName(const std::string& name)
{
  if(name.size() < 2 || name[0] != '.')
    return false;
  const size_t dash = name.rfind('-');
  if(dash == std::string::npos || name.size() - dash - 1 != 6)
    return false;
  for(size_t k = dash + 1; k < name.size(); ++k)
    if(!std::isalnum(static_cast<unsigned char>(name[k])))
      return false;
  for(const char* what : {".tmp", ".old", ".merge"})
  {
    const std::string tag = what;
    if(dash > tag.size() && name.compare(dash - tag.size(), tag.size(), tag) == 0)
      return true;
  }
  return false;
}

// The temporary folders of other runs, tunes and merges in `own`'s parent.
std::vector<std::string> strayFoldersBeside(const fs::path& own)
{
  std::vector<std::string> strays;
  std::error_code          ec;
  for(const fs::directory_entry& entry : fs::directory_iterator(own.parent_path(), ec))
    if(entry.path() != own && entry.is_directory(ec) && isSiblingFolderName(entry.path().filename().string()))
      strays.push_back(entry.path().string() +
                       ": a temporary folder of a run, tune or merge that was killed (or is running now); remove it "
                       "if none is running");
  std::sort(strays.begin(), strays.end());
  return strays;
}

void removeQuietly(const fs::path& folder)
{
  std::error_code ec;
  fs::remove_all(folder, ec);
}

}  // namespace

bool isResultsFolder(const fs::path& folder)
{
  // A run's folder has run.json, a tune's tune.json.
  // Read as any outside file: a FIFO or a device named run.json in --out
  // must not block or exhaust memory; such a folder is no results folder.
  for(const char* name : {"run.json", "tune.json"})
  {
    try
    {
      const std::optional<std::string> text = readOutsideFileIfPresent(folder / name, kMaxRecordFileBytes);
      if(!text)
        continue;
      const nlohmann::json run = parseJsonText(*text, (folder / name).string());  // throws when nested too deep
      if(run.is_object() && run.contains("tool") && run["tool"] == "clusterlab")
        return true;
    }
    catch(const std::runtime_error&)
    {
    }
  }
  return false;
}

fs::path makeSiblingFolder(const fs::path& path, const std::string& what)
{
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::string    name   = ".";  // not "." + ...: GCC 12 warns wrongly (-Wrestrict)
  name += path.filename().string();
  name += "." + what + "-XXXXXX";
  name = (parent / name).string();
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  if(::mkdtemp(buffer.data()) == nullptr)
    throw std::runtime_error(parent.string() + ": cannot create a folder in it: " + std::strerror(errno));
  // mkdtemp makes it private (0700); a results folder gets the usual mode.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  std::error_code ec;
  fs::permissions(buffer.data(), fs::perms::all & ~fs::perms(mask), ec);
  return fs::path(buffer.data());
}

ResultsFolder::ResultsFolder(const std::string& out, const std::string& sceneName)
    : m_destination(out.empty() ? fs::path("results/runs") / (sceneName + "-" + timestamp()) : fs::path(out)),
      m_default(out.empty())
{
  if(m_destination.filename().empty())  // "dir/": the folder's own name
    m_destination = m_destination.parent_path();
  if(!m_default)
    checkDestination(m_destination);
  std::error_code ec;
  if(const fs::path parent = m_destination.parent_path(); !parent.empty())
  {
    fs::create_directories(parent, ec);
    if(ec)
      throw std::runtime_error(parent.string() + ": cannot create the results folder's parent: " + ec.message());
  }
  m_temporary = makeSiblingFolder(m_destination, "tmp");
  m_strays    = strayFoldersBeside(m_temporary);
}

ResultsFolder::~ResultsFolder()
{
  if(!m_committed)
    removeQuietly(m_temporary);
}

std::string ResultsFolder::inside(const std::string& path) const
{
  if(path.empty())
    return path;
  const fs::path destination = fs::absolute(m_destination).lexically_normal();
  const fs::path relative    = fs::absolute(path).lexically_normal().lexically_relative(destination);
  if(relative.empty() || *relative.begin() == "..")
    return path;
  return (m_temporary / relative).lexically_normal().string();
}

fs::path ResultsFolder::commit()
{
  m_committed = true;  // from here on the results are kept, in place or in the temporary folder
  return m_default ? commitDefault() : commitReplacing();
}

// The first free name of SCENE-TIME, SCENE-TIME-2, ...: renameat2 with
// RENAME_NOREPLACE fails instead of replacing a folder another run made.
fs::path ResultsFolder::commitDefault()
{
  for(int k = 1; k <= 1000; ++k)
  {
    const fs::path name = k == 1 ? m_destination : fs::path(m_destination.string() + "-" + std::to_string(k));
    if(::renameat2(AT_FDCWD, m_temporary.c_str(), AT_FDCWD, name.c_str(), RENAME_NOREPLACE) == 0)
      return name;
    if(errno != EEXIST && errno != ENOTEMPTY)
      throw std::runtime_error(name.string() + ": cannot move the results in place (" + std::strerror(errno) +
                               "); they are in " + m_temporary.string());
  }
  throw std::runtime_error(m_destination.string() + ": no free name; the results are in " + m_temporary.string());
}

// An absent or empty destination is replaced by one rename; a previous
// results folder is renamed aside first and deleted after.
fs::path ResultsFolder::commitReplacing()
{
  const std::string kept = "; the results are in " + m_temporary.string();
  fs::path          aside;
  if(fs::exists(fs::symlink_status(m_destination)) && !isEmptyFolder(m_destination))
  {
    if(!fs::is_directory(fs::symlink_status(m_destination)) || !isResultsFolder(m_destination))
      throw std::runtime_error(m_destination.string() + " changed during the run and is no results folder" + kept);
    aside = makeSiblingFolder(m_destination, "old");
    if(std::rename(m_destination.c_str(), aside.c_str()) != 0)
      throw std::runtime_error(m_destination.string() + ": cannot move the previous results aside (" +
                               std::strerror(errno) + ")" + kept);
  }
  if(std::rename(m_temporary.c_str(), m_destination.c_str()) != 0)
  {
    const std::string reason = std::strerror(errno);
    if(!aside.empty())
      std::rename(aside.c_str(), m_destination.c_str());
    throw std::runtime_error(m_destination.string() + ": cannot move the results in place (" + reason + ")" + kept);
  }
  if(!aside.empty())
    removeQuietly(aside);
  return m_destination;
}

}  // namespace clusterlab
