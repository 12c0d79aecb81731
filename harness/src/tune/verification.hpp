// The tune's last step: is its best point faster than the default in
// measured time? The search ranks points by a deterministic objective; this
// checks the answer against the clock, with a stated sequential rule, and
// goes on measuring until the rule decides or a cap is reached.
//
// A round measures the default and the best back to back (alternating which
// goes first), so each round is a pair measured in the same state of the
// machine. A round is a win when the best's two-level/flat throughput ratio
// is higher (higher is faster), a loss when lower; ties are dropped.
//
// Rule: Wald's sequential probability ratio test on the signs of the rounds
// (A. Wald, "Sequential Tests of Statistical Hypotheses", 1945). The null
// hypothesis is "each round is won with probability 1/2"; the test is sized
// for an effect that wins kEffectWinShare of the rounds (faster) or loses
// them (slower). After w wins and l losses the log likelihood ratio of
// "faster" against no difference is
//     w ln(2 s) + l ln(2 (1 - s)),        s = kEffectWinShare
// (w and l swapped for "slower"). It decides "faster" (or "slower") once
// that ratio reaches ln((1 - beta) / alpha), and "no difference" once both
// fall to ln(beta / (1 - alpha)). With s = 0.8, alpha 0.05, beta 0.1:
//     a win adds 0.470 for "faster", a loss takes 0.916 away;
//     "faster" needs 2.890: 7 wins in a row, or 9 wins and 1 loss, ...;
//     "no difference" needs both at or below -2.251: 10 rounds split 5-5.
// Undecided at the cap, the verdict is "cannot tell", with the further
// rounds the rule would need if the share of wins seen so far held: each
// round moves a ratio by its expected step at that share, toward the
// boundary the step points to.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab::tune {

inline constexpr double   kSequentialAlpha      = 0.05;  // chance of a difference declared that is not there
inline constexpr double   kSequentialBeta       = 0.10;  // chance of missing an effect of the size below
inline constexpr double   kEffectWinShare       = 0.8;   // the effect the test is sized for: 4 rounds in 5
inline constexpr uint32_t kDefaultVerifyRepeats = 40;    // the cap in rounds
inline constexpr double   kDefaultVerifySeconds = 600;   // the cap in seconds

struct Verdict
{
  uint32_t    wins = 0, losses = 0, ties = 0;
  double      p          = 1.0;            // two-sided exact sign test of the rounds so far, for the record
  bool        decided    = false;          // the sequential rule reached a boundary
  std::string verdict    = "cannot tell";  // "faster", "slower", "no difference" or "cannot tell"
  uint32_t    roundsMore = 0;  // "cannot tell": further rounds the rule would need at the share of wins seen
                               // (0 when decided, or when no round was won or lost)
};

// Two-sided exact sign test of `wins` against `losses`.
double signTestP(uint32_t wins, uint32_t losses);

// The sequential rule on the rounds so far: `defaultRatios[r]` and
// `bestRatios[r]` are round r's throughput ratios (higher is faster).
Verdict sequentialVerdict(const std::vector<double>& defaultRatios, const std::vector<double>& bestRatios);

// What the tune concludes from the verdicts of its objective's ray kind, one
// per scene: "take the best" when it is faster on every scene, "keep the
// default" when it is slower on one or no different on all that decided
// (none faster), "cannot tell" otherwise.
std::string decisionOf(const std::vector<Verdict>& verdicts);

}  // namespace clusterlab::tune
