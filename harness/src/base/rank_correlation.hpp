// Spearman's rank correlation: which deterministic metric follows the
// measured traversal time across a sweep's points.
#pragma once

#include <optional>
#include <vector>

namespace clusterlab {

// Ranks from 1, tied values sharing the mean of their ranks.
std::vector<double> ranks(const std::vector<double>& values);

// The Pearson correlation of the ranks of x and y (equal lengths), in
// [-1, 1]; none for fewer than 3 pairs or when either side is constant (no
// order to correlate).
std::optional<double> spearman(const std::vector<double>& x, const std::vector<double>& y);

// The two-sided permutation p-value of spearman(x, y): the share of the
// orderings of y whose |rho| is at least the observed one. Exact for n <= 8
// (all n! orderings); above, 20,000 shuffles from a fixed seed plus the
// observed ordering, so the same data give the same p on every machine.
// None when spearman is none.
std::optional<double> spearmanPermutationP(const std::vector<double>& x, const std::vector<double>& y);

// Fewer pairs than this and a rank correlation is not reported: with 7
// points a rho of 0.71 still has p = 0.09 (two-sided), so little that is
// printed would mean anything.
inline constexpr size_t kMinCorrelationPoints = 8;

// The noise ceiling of a deterministic metric's correlation with a measured
// figure whose two half-measurements correlate by `splitHalfRho` across the
// points: the measured figure's reliability by the Spearman-Brown formula,
// 2r / (1 + r), and no correlation with it can exceed its square root.
// 0 for r <= 0 (the measurement carries no order).
double noiseCeiling(double splitHalfRho);

}  // namespace clusterlab
