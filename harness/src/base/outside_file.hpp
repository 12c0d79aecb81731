// Reading a file that anyone may have put in our way: a results file handed
// back to merge, resume, compare, tune or replay, a .clu file. Such a path
// may name a FIFO (reading it blocks until a writer comes, and SIGTERM does
// not end the wait), a device (/dev/zero never ends), a folder, a symlink
// loop or a file far larger than any we write. Every reader goes through
// here: the path is stat'ed first and only a regular file is opened
// (O_NONBLOCK, so a FIFO swapped in after the stat cannot block the open
// either), its size is checked against the limit of its kind before a byte
// is read, and every refusal is one line that starts with the path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace clusterlab {

// The largest file of each kind the harness reads back. Each is far above
// what the harness writes (a run.json of 8 methods and 3 views is about
// 60 KB; a points.jsonl record about 3 KB, so 1 GiB holds some 300,000
// points, four times a large sharded grid) and low enough that reading and
// parsing it fits in memory.
inline constexpr uint64_t kMaxRecordFileBytes = uint64_t(64) << 20;  // run.json, sweep.json, tune.json, compare.json
inline constexpr uint64_t kMaxPointsFileBytes = uint64_t(1) << 30;   // points.jsonl
inline constexpr uint64_t kMaxCluFileBytes    = uint64_t(4) << 30;   // .clu: 12 + 8 * 2^28 + 4 * 2^28 < 4 GiB

// The bytes of the regular file at `path`, at most `maxBytes` of them.
// Throws std::runtime_error "PATH: REASON" when nothing is there, when it is
// a folder, a FIFO, a device or a socket, when it cannot be opened or read,
// or when it is larger than `maxBytes`.
std::string readOutsideFile(const std::filesystem::path& path, uint64_t maxBytes);

// The same, but nothing (no error) when no file of any kind is at `path`
// (a dangling symlink counts as something there, and is refused).
std::optional<std::string> readOutsideFileIfPresent(const std::filesystem::path& path, uint64_t maxBytes);

// Throws as readOutsideFile would, without reading: for readers that open
// the file themselves (they must still not be handed a FIFO or a device).
// Returns the file's size.
uint64_t checkOutsideFile(const std::filesystem::path& path, uint64_t maxBytes);

}  // namespace clusterlab
