// libFuzzer target: the bytes as a sweep folder's files, read as
// `sweep --resume` and `merge` read them: as points.jsonl (a truncated last
// line dropped, and every line whole) and as sweep.json, whose grid is then
// turned back into knob lists. Each reader succeeds or throws
// std::runtime_error with one line that starts with the file's path; a
// record it keeps has a key, and the bytes it keeps are whole lines.
#include "base/json_file.hpp"
#include "fuzz_files.hpp"
#include "records/grid_lists.hpp"
#include "records/record_key.hpp"
#include "records/sweep_folder.hpp"
#include "records/sweep_points.hpp"

#include <filesystem>
#include <stdexcept>

namespace {

using namespace clusterlab;
using fuzz::require;
using fuzz::requireClearLineMessage;
using fuzz::requireClearMessage;

void readAsPoints(const uint8_t* data, size_t size)
{
  const std::string path = fuzz::writeFuzzFile("points.jsonl", data, size);
  for(const LastLine last : {LastLine::dropIfTruncated, LastLine::mustBeWhole})
  {
    try
    {
      const PointLines lines = readPointLines(path, last);
      require(lines.wholeBytes <= size, "the kept bytes lie inside the file");
      require(lines.wholeBytes == 0 || data[lines.wholeBytes - 1] == '\n', "the kept bytes are whole lines");
      require(last == LastLine::dropIfTruncated || !lines.droppedLast, "merge drops no line");
      for(const nlohmann::json& record : lines.records)
        recordKey(record);  // throws, so the fuzzer reports it, for a record kept without a key
    }
    catch(const std::runtime_error& e)
    {
      requireClearLineMessage(e.what(), path, data, size);
    }
  }
}

void readAsSweepJson(const uint8_t* data, size_t size)
{
  const std::filesystem::path folder = fuzz::fuzzFolder() / "sweep";
  std::filesystem::create_directories(folder);
  const std::string path = fuzz::writeFuzzFile("sweep/sweep.json", data, size);
  try
  {
    const nlohmann::json sweep = readSweepJson(folder.string());
    // As merge reads the grid: every failure names the file.
    try
    {
      interpretJson(path, [&] { return listsFromGridJson(sweep["grid"]); });
    }
    catch(const std::runtime_error& e)
    {
      const std::string what = e.what();
      requireClearMessage(what.rfind(path, 0) == 0 ? what : path + ": " + what, path, data, size);
    }
  }
  catch(const std::runtime_error& e)
  {
    requireClearMessage(e.what(), path, data, size);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  readAsPoints(data, size);
  readAsSweepJson(data, size);
  return 0;
}
