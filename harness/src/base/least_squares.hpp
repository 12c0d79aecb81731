// Least squares for the cost model's calibration (sweep/calibrate.hpp):
// small dense systems, a few unknowns and a few hundred rows, solved
// exactly enough to read their figures, and deterministically.
#pragma once

#include <cstddef>
#include <vector>

namespace clusterlab {

using Matrix = std::vector<std::vector<double>>;  // rows

// Solves the square system a * x = b by Gaussian elimination with partial
// pivoting; false when a pivot is (relatively to a's largest entry) zero.
bool solveLinear(Matrix a, std::vector<double> b, std::vector<double>& x);

struct NonNegativeFit
{
  bool                solved = false;  // false: a chosen set of columns is linearly dependent
  std::vector<double> x;               // >= 0, every one
  std::vector<bool>   atZero;          // held at 0 by the constraint (or an all-zero column)
  double              residual = 0;    // sum of squared residuals
  // Standard errors of the free unknowns, sqrt(sigma^2 (A_P^T A_P)^-1 [i][i])
  // with sigma^2 = residual / (rows - free unknowns); 0 where held at zero
  // or without a degree of freedom left.
  std::vector<double> errors;
};

// min |a x - y|^2 subject to x >= 0: Lawson and Hanson's active-set method
// (Solving Least Squares Problems, 1974, chapter 23). Unknowns start held at
// zero; the one whose freeing would lower the residual fastest is freed, the
// free ones are solved unconstrained, and where that solution would take
// one below zero the step stops at the bound and that one is held again.
// The columns are scaled to unit length first, so that counts of very
// different sizes (one per ray, tens of nodes) share one tolerance.
NonNegativeFit nonNegativeLeastSquares(const Matrix& a, const std::vector<double>& y);

}  // namespace clusterlab
