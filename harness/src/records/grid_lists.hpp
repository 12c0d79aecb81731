// A sweep.json's grid read back into knob lists (merge, and the fuzz target
// of sweep.json): every value's type and range checked before it is
// converted. Light: no Embree, no options.
#pragma once

#include "records/knob_lists.hpp"

#include <nlohmann/json.hpp>

namespace clusterlab {

// The lists back from gridJson's text. Throws std::runtime_error naming the
// list and the value that is not what the list holds.
KnobLists listsFromGridJson(const nlohmann::json& grid);

}  // namespace clusterlab
