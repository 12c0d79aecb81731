// The tune's last step: is its best point faster than the default in
// measured time? The search ranks points by a deterministic objective; this
// checks the answer against the clock, with a stated rule.
//
// Rule: `repeats` rounds, each measuring the default and the best back to
// back (alternating which goes first), so each round is a pair measured in
// the same state of the machine. A round is a win when the best's
// two-level/flat throughput ratio is higher, a loss when lower, and ties are
// dropped. The two-sided sign test (exact binomial, p = 1/2) gives p; the
// verdict is "faster" or "slower" when p < 0.1 in that direction, else "not
// distinguishable". With 5 rounds only 5-0 decides (p = 0.0625); 4-1 has
// p = 0.375.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab::tune {

inline constexpr double   kVerdictAlpha         = 0.1;
inline constexpr uint32_t kDefaultVerifyRepeats = 5;

struct Verdict
{
  uint32_t    wins = 0, losses = 0, ties = 0;
  double      p       = 1.0;
  std::string verdict = "not distinguishable";  // "faster", "slower" or "not distinguishable"
};

// Two-sided exact sign test of `wins` against `losses`.
double signTestP(uint32_t wins, uint32_t losses);

// `defaultRatios[r]` and `bestRatios[r]`: round r's throughput ratios (higher is faster).
Verdict verdictOf(const std::vector<double>& defaultRatios, const std::vector<double>& bestRatios);

}  // namespace clusterlab::tune
