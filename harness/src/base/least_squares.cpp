#include "base/least_squares.hpp"

#include <algorithm>
#include <cmath>

namespace clusterlab {

bool solveLinear(Matrix a, std::vector<double> b, std::vector<double>& x)
{
  const size_t n     = b.size();
  double       scale = 0;
  for(const auto& r : a)
    for(double v : r)
      scale = std::max(scale, std::fabs(v));
  for(size_t c = 0; c < n; ++c)
  {
    size_t pivot = c;
    for(size_t r = c + 1; r < n; ++r)
      if(std::fabs(a[r][c]) > std::fabs(a[pivot][c]))
        pivot = r;
    if(!(std::fabs(a[pivot][c]) > 1e-12 * scale))
      return false;
    std::swap(a[c], a[pivot]);
    std::swap(b[c], b[pivot]);
    for(size_t r = c + 1; r < n; ++r)
    {
      const double f = a[r][c] / a[c][c];
      for(size_t k = c; k < n; ++k)
        a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  x.assign(n, 0.0);
  for(size_t c = n; c-- > 0;)
  {
    double v = b[c];
    for(size_t k = c + 1; k < n; ++k)
      v -= a[c][k] * x[k];
    x[c] = v / a[c][c];
  }
  return true;
}

namespace {

// The normal equations restricted to the free unknowns, solved, and
// scattered back with zeros for the held ones.
bool solveFree(const Matrix& ata, const std::vector<double>& atb, const std::vector<bool>& free, std::vector<double>& s)
{
  std::vector<size_t> index;
  for(size_t i = 0; i < free.size(); ++i)
    if(free[i])
      index.push_back(i);
  Matrix              sub(index.size(), std::vector<double>(index.size()));
  std::vector<double> rhs(index.size()), solution;
  for(size_t i = 0; i < index.size(); ++i)
  {
    rhs[i] = atb[index[i]];
    for(size_t j = 0; j < index.size(); ++j)
      sub[i][j] = ata[index[i]][index[j]];
  }
  if(!solveLinear(sub, rhs, solution))
    return false;
  s.assign(free.size(), 0.0);
  for(size_t i = 0; i < index.size(); ++i)
    s[index[i]] = solution[i];
  return true;
}

}  // namespace

namespace {

// The normal equations of the problem with every column scaled to unit
// length (an all-zero column keeps length 0 and stays out).
struct ScaledNormalEquations
{
  Matrix              ata;
  std::vector<double> atb, length;
};

ScaledNormalEquations scaledNormalEquations(const Matrix& a, const std::vector<double>& y, size_t n)
{
  ScaledNormalEquations e{Matrix(n, std::vector<double>(n, 0.0)), std::vector<double>(n, 0.0),
                          std::vector<double>(n, 0.0)};
  for(const auto& r : a)
    for(size_t j = 0; j < n; ++j)
      e.length[j] += r[j] * r[j];
  for(double& l : e.length)
    l = std::sqrt(l);
  for(size_t r = 0; r < a.size(); ++r)
    for(size_t i = 0; i < n; ++i)
    {
      if(e.length[i] == 0)
        continue;
      const double ai = a[r][i] / e.length[i];
      e.atb[i] += ai * y[r];
      for(size_t j = 0; j < n; ++j)
        if(e.length[j] > 0)
          e.ata[i][j] += ai * a[r][j] / e.length[j];
    }
  return e;
}

// Lawson and Hanson's iterations on the scaled equations: `free` and `x`
// (scaled) in and out; false when a free set's system is singular.
bool activeSet(const ScaledNormalEquations& e, double tolerance, std::vector<bool>& free, std::vector<double>& x)
{
  const size_t        n = x.size();
  std::vector<double> s;
  // Each outer step frees one unknown; each inner step holds at least one
  // again, so 3n outer steps is far more than the method needs (it ends in
  // a finite number, Lawson and Hanson's theorem 23.3).
  for(size_t step = 0; step < 3 * n + 3; ++step)
  {
    size_t best     = n;
    double gradient = tolerance;
    for(size_t j = 0; j < n; ++j)
    {
      if(free[j] || e.length[j] == 0)
        continue;
      double w = e.atb[j];
      for(size_t k = 0; k < n; ++k)
        w -= e.ata[j][k] * x[k];
      if(w > gradient)
        gradient = w, best = j;
    }
    if(best == n)
      return true;
    free[best] = true;
    for(size_t inner = 0; inner <= n; ++inner)
    {
      if(!solveFree(e.ata, e.atb, free, s))
        return false;
      bool   feasible = true;
      double alpha    = 1.0;
      for(size_t i = 0; i < n; ++i)
        if(free[i] && s[i] <= 0)
          feasible = false, alpha = std::min(alpha, x[i] > s[i] ? x[i] / (x[i] - s[i]) : 0.0);
      if(feasible)
      {
        x = s;
        break;
      }
      for(size_t i = 0; i < n; ++i)
      {
        x[i] += alpha * (s[i] - x[i]);
        if(free[i] && x[i] <= 1e-15)
          free[i] = false, x[i] = 0;
      }
    }
  }
  return true;
}

}  // namespace

NonNegativeFit nonNegativeLeastSquares(const Matrix& a, const std::vector<double>& y)
{
  const size_t   rows = a.size(), n = rows ? a[0].size() : 0;
  NonNegativeFit fit;
  fit.x.assign(n, 0.0);
  fit.atZero.assign(n, true);
  fit.errors.assign(n, 0.0);
  const ScaledNormalEquations e       = scaledNormalEquations(a, y, n);
  double                      yLength = 0;
  for(double v : y)
    yLength += v * v;
  std::vector<bool>   free(n, false);
  std::vector<double> x(n, 0.0);
  if(!activeSet(e, 1e-10 * std::max(std::sqrt(yLength), 1e-300), free, x))
    return fit;
  fit.solved       = true;
  size_t freeCount = 0;
  for(size_t j = 0; j < n; ++j)
  {
    fit.x[j]      = e.length[j] > 0 ? std::max(0.0, x[j]) / e.length[j] : 0.0;
    fit.atZero[j] = !free[j];
    freeCount += free[j] ? 1 : 0;
  }
  for(size_t r = 0; r < rows; ++r)
  {
    double predicted = 0;
    for(size_t j = 0; j < n; ++j)
      predicted += a[r][j] * fit.x[j];
    fit.residual += (y[r] - predicted) * (y[r] - predicted);
  }
  if(rows > freeCount && freeCount > 0)
  {
    // Scaled covariance sigma^2 (A_s^T A_s)^-1, unscaled by the lengths.
    const double variance = fit.residual / double(rows - freeCount);
    for(size_t k = 0; k < n; ++k)
    {
      if(!free[k])
        continue;
      std::vector<double> unit(n, 0.0), column;
      unit[k] = 1.0;
      if(solveFree(e.ata, unit, free, column))
        fit.errors[k] = std::sqrt(std::max(0.0, variance * column[k])) / e.length[k];
    }
  }
  return fit;
}

}  // namespace clusterlab
