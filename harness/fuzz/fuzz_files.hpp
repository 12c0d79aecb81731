// What the harness's fuzz targets share: each input is written to a file in
// one temporary folder per process (the loaders take paths, and a buffer URI
// must name a file beside the scene), and a failure must be a one-line
// message that starts with the path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace clusterlab::fuzz {

// The process's temporary folder, made on first use and removed at exit.
const std::filesystem::path& fuzzFolder();

// Writes `size` bytes to `name` in fuzzFolder() and returns its path.
std::string writeFuzzFile(const std::string& name, const uint8_t* data, size_t size);

// Aborts, so that libFuzzer reports the input, when `condition` is false.
void require(bool condition, const char* what);

// Aborts unless `message` is one line that starts with "PATH: " and holds no
// raw text of a C++ exception ("std::", "vector::", "basic_string", "_M_")
// that the input itself does not hold: a parser's message may quote the file.
void requireClearMessage(const std::string& message, const std::string& path, const uint8_t* input, size_t size);

// The same for readers of line-based files, whose messages may start with
// "PATH:LINE: " instead.
void requireClearLineMessage(const std::string& message, const std::string& path, const uint8_t* input, size_t size);

}  // namespace clusterlab::fuzz
