// What a tune is asked (TuneOptions) and what it found (TuneOutcome): the
// types tune.cpp makes and tune_report.cpp writes, apart from both.
#pragma once

#include "measure/run_options.hpp"
#include "tune/tune_objective.hpp"
#include "tune/tune_search.hpp"
#include "tune/verification.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace clusterlab::tune {

struct TuneOptions
{
  // Image, views, AO, threads, Embree and the sizes and other knobs of the
  // default config; its scene, methods, underfill and overlap are not used.
  RunOptions               run;
  std::vector<std::string> scenes{"terrain"};
  std::string              objective                 = kDefaultObjective;
  size_t                   budget                    = 40;
  double                   maxClustersRatio          = 0.0;                    // 0: no bound
  double                   maxClusteringSecondsRatio = 0.0;                    // 0: no bound
  uint32_t                 verifyRepeats             = kDefaultVerifyRepeats;  // the cap in rounds; 0: no verification
  double                   verifySeconds             = kDefaultVerifySeconds;  // the cap in seconds
  bool                     tuneSizes                 = false;
  bool                     pictures                  = true;
};

// Accepted ranges of tune's own options.
constexpr size_t   kMaxBudget        = 10'000;
constexpr double   kMaxClustersRatio = 1000.0;
constexpr uint32_t kMaxVerifyRepeats = 1000;
constexpr double   kMaxVerifySeconds = 86'400;
// A best that costs more than these over the default is named in the decision line.
constexpr double kNotedClustersRatio          = 1.10;
constexpr double kNotedClusteringSecondsRatio = 2.0;
constexpr size_t kMaxScenes                   = 64;

// What one point measured on one scene.
struct SceneFigures
{
  double   objective         = 0.0;
  uint32_t clusters          = 0;
  double   aoRatio           = 0.0;  // AO rays, two-level over flat throughput (timing: not an objective)
  double   clusteringSeconds = 0.0;
};

struct TunePoint
{
  ClusterSettings           settings;
  std::vector<SceneFigures> scenes;      // in the order of the scenes
  Evaluation                evaluation;  // the score (geometric mean of ratios) and feasibility
  int                       round = 0;
};

struct TuneOutcome
{
  std::vector<std::string> sceneNames;
  std::vector<Knob>        knobs;
  std::vector<TunePoint>   points;  // in the order tried; points[0] is the default config
  size_t                   best = kNone, coarseBest = kNone;
  std::string              stopped;
  // Per scene, morton and index at the best point's max size.
  std::vector<std::vector<std::pair<std::string, SceneFigures>>> baselines;
  // Per scene, the best against the default in measured time
  // (verification.hpp); empty when not verified (and `verifyNote` says why).
  struct SceneVerification
  {
    std::vector<double> defaultPrimary, bestPrimary, defaultAo, bestAo;  // throughput ratios per round
    Verdict             primary, ao;
  };
  std::vector<SceneVerification> verification;
  std::string                    verifyNote;
  uint32_t                       verifyRoundsUsed  = 0;
  double                         verifySecondsUsed = 0.0;
  std::string                    verifyStopped;  // why the rounds stopped: decided, or which cap
  // "take the best", "keep the default" or "cannot tell" (decisionOf), on the
  // objective's ray kind (`decidedOn`: "primary" or "AO"); empty when not verified.
  std::string decision, decidedOn;
  std::string decisionCosts;  // the best's extra clusters or clustering time, when above the noted ratios
};

}  // namespace clusterlab::tune
