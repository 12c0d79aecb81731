// Numbers as people read them back: the shortest decimal that reads back as
// the same float32, so a knob recorded as 0.3f prints as 0.3, never as
// 0.30000001192092896 (its value as a double).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace clusterlab {

// `value` rounded to float, in the fewest significant digits (at most 9)
// that read back as that float; "%g" style ("1e-07", "320").
std::string shortestFloatText(double value);

// A config value as a person reads it: a non-integral number by
// shortestFloatText, a string without quotes, anything else as JSON.
std::string configValueText(const nlohmann::json& value);
// A config object as "knob=value knob=value" in key order; "(no config)"
// when empty. Float32 knobs print uniquely, so the text also tells configs apart.
std::string configText(const nlohmann::json& config);

}  // namespace clusterlab
