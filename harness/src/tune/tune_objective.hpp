// The deterministic metrics `clusterlab tune` can minimise, read from a
// measured method. Timing figures are not offered: a tune must give the same
// answer on every run of a machine.
#pragma once

#include "base/metric_catalogue.hpp"
#include "measure/run_record.hpp"

#include <string>

namespace clusterlab::tune {

// The default objective: the exact count of cluster boxes an AO ray's
// segment pierces. Unlike Embree's visits it does not depend on the CPU's
// ISA (4- or 8-wide BVHs), so a tune gives the same answer on every machine.
inline constexpr const char* kDefaultObjective = kDefaultRankingMetric;

// "pierced_per_ao_ray, pierced_per_primary_ray, visits_per_ao_ray, ...": the
// names --objective takes, for the help and the error.
std::string objectiveNames();
bool        isObjective(const std::string& name);

// The metric `name` of a clustered result (lower is better for all).
// Throws std::runtime_error for flat (no clusters) or an unknown name.
double objectiveValue(const MethodResult& result, const FlatFigures& flat, const std::string& name);

}  // namespace clusterlab::tune
