// Writing a result file so that a full disk is an error, never a short file
// in a folder that looks complete. std::ofstream reports a failed write only
// when its buffer is flushed, and nobody checks the destructor's close: a run
// on a full file system exited 0 with an empty summary.txt. Here every
// write(2) and the close(2) are checked, and the message names the file and
// the reason ("No space left on device").
#pragma once

#include <filesystem>
#include <string_view>

namespace clusterlab {

// `text` as the whole of `path` (created, or truncated). Throws
// std::runtime_error "PATH: cannot write (REASON)"; the partial file is
// removed.
void writeFileChecked(const std::filesystem::path& path, std::string_view text);

// The same into a temporary file beside `path`, flushed to disk and renamed
// over it: `path` is then the old file or the whole new one, never a torn
// one, and a symlink or a FIFO at `path` is replaced, never written through.
void replaceFileChecked(const std::filesystem::path& path, std::string_view text);

}  // namespace clusterlab
