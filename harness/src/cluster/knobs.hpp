// The clustering knobs, named once. Each has the key that run.json,
// points.jsonl and a sweep's grid record it by (a method's config) and the
// command-line option that sets it; ClusterSettings holds their values.
#pragma once

#include "cluster/clusterlib_input.hpp"

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace clusterlab {

struct ClusterSettings
{
  uint32_t  minSize           = 32;
  uint32_t  maxSize           = 128;
  float     underfill         = 0.1f;
  float     overlap           = 0.1f;
  uint32_t  presplit          = 0;
  uint32_t  maxVertices       = 0;  // 0: no limit
  float     underfillVertices = 0.0f;
  Adjacency adjacency         = Adjacency::none;
};
// One setting of a method as the results record it: its key and its value
// (as the settings hold it, so a float stays a float).
struct ConfigValue
{
  std::string                                key;
  std::variant<uint32_t, float, std::string> value;
};

struct KnobName
{
  const char* key;     // in a method's config: "min_size"
  const char* option;  // on the command line: "--min-size"
};

namespace knob {
inline constexpr KnobName kMaxSize{"max_size", "--max-size"};
inline constexpr KnobName kMinSize{"min_size", "--min-size"};
inline constexpr KnobName kUnderfill{"cost_underfill", "--underfill"};
inline constexpr KnobName kOverlap{"cost_overlap", "--overlap"};
inline constexpr KnobName kPresplit{"presplit_threshold", "--presplit"};
inline constexpr KnobName kMaxVertices{"max_vertices", "--max-vertices"};
inline constexpr KnobName kUnderfillVertices{"cost_underfill_vertices", "--underfill-vertices"};
inline constexpr KnobName kAdjacency{"adjacency", "--adjacency"};
}  // namespace knob

// Every knob, in the order configs list them.
const std::vector<KnobName>& knobNames();

// The knob of `key` as `settings` hold it.
ConfigValue knobValue(const KnobName& knob, const ClusterSettings& settings);

// The inverse: `settings` with the knob `value.key` set to `value.value`.
// Throws std::runtime_error naming the key for a key that is no knob, a
// value of the wrong kind (a text for a count, a negative or fractional
// count) or an unknown adjacency.
void setKnob(ClusterSettings& settings, const ConfigValue& value);

}  // namespace clusterlab
