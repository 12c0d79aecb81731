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

}  // namespace clusterlab
