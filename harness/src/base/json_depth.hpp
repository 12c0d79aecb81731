// How deeply a JSON text nests, found without recursion so that a hostile
// file cannot exhaust the stack while it is measured.
#pragma once

#include <cstddef>
#include <string_view>

namespace clusterlab {

// JSON nesting (objects and arrays) deeper than this is refused before any
// parser sees the text: the glTF loader's parser and its conversion of
// `extras` and `extensions` recurse once per level, and every JSON file the
// harness reads back is held to the same limit. glTF itself needs fewer than
// 10 levels, run.json fewer than 8.
inline constexpr size_t kMaxJsonDepth = 256;

// True when some object or array of `text` lies more than `limit` levels deep
// (the outermost one is level 1). Brackets inside strings, escaped quotes
// included, do not count. The text need not be valid JSON: the scan only
// counts, and the parser that runs afterwards judges the rest.
bool jsonNestedDeeperThan(std::string_view text, size_t limit);

}  // namespace clusterlab
