#include "sweep/calibrate.hpp"

#include "records/sweep_points.hpp"
#include "sweep/sweep_summary.hpp"
#include "trace/cost_model.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace clusterlab {
namespace {

using nlohmann::json;
using Matrix = std::vector<std::vector<double>>;

// The sample's row of the design matrix: a one for its scene's base, then
// its node, instance and triangle counts.
std::vector<double> row(const CalibrationSample& s, size_t scenes)
{
  std::vector<double> r(scenes + 3, 0.0);
  r[s.scene]    = 1.0;
  r[scenes]     = s.topNodes + s.nodes;
  r[scenes + 1] = s.instances;
  r[scenes + 2] = s.triangles;
  return r;
}

// Solves a * x = b by Gaussian elimination with partial pivoting; false
// when a pivot is (relatively) zero.
bool solve(Matrix a, std::vector<double> b, std::vector<double>& x)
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

double dot(const std::vector<double>& a, const std::vector<double>& b)
{
  double sum = 0;
  for(size_t i = 0; i < a.size(); ++i)
    sum += a[i] * b[i];
  return sum;
}

double number(const json& record, const std::string& key)
{
  const double v = metricOf(record, key);
  return std::isfinite(v) ? v : std::nan("");
}

}  // namespace

CalibrationFit fitCostWeights(const std::vector<CalibrationSample>& samples)
{
  CalibrationFit fit;
  fit.samples   = samples.size();
  size_t scenes = 0;
  for(const CalibrationSample& s : samples)
    scenes = std::max(scenes, s.scene + 1);
  const size_t unknowns = scenes + 3;
  if(samples.size() < unknowns + 1)
    return fit;
  Matrix              ata(unknowns, std::vector<double>(unknowns, 0.0));
  std::vector<double> atb(unknowns, 0.0), x;
  for(const CalibrationSample& s : samples)
  {
    const std::vector<double> r = row(s, scenes);
    for(size_t i = 0; i < unknowns; ++i)
    {
      atb[i] += r[i] * s.secondsPerRay;
      for(size_t j = 0; j < unknowns; ++j)
        ata[i][j] += r[i] * r[j];
    }
  }
  if(!solve(ata, atb, x))
    return fit;
  fit.solved = true;
  fit.base.assign(x.begin(), x.begin() + std::ptrdiff_t(scenes));
  fit.node = x[scenes], fit.instance = x[scenes + 1], fit.triangle = x[scenes + 2];
  double mean = 0;
  for(const CalibrationSample& s : samples)
    mean += s.secondsPerRay / double(samples.size());
  double residual = 0, total = 0;
  for(const CalibrationSample& s : samples)
  {
    const double predicted = dot(row(s, scenes), x);
    residual += (s.secondsPerRay - predicted) * (s.secondsPerRay - predicted);
    total += (s.secondsPerRay - mean) * (s.secondsPerRay - mean);
  }
  fit.rSquared = total > 0 ? 1.0 - residual / total : 0.0;
  // Standard errors: sqrt(sigma^2 * (A^T A)^-1 [i][i]), sigma^2 the
  // residual variance with samples - unknowns degrees of freedom.
  const double           variance = residual / double(samples.size() - unknowns);
  std::array<double*, 3> errors   = {&fit.nodeError, &fit.instanceError, &fit.triangleError};
  for(size_t k = 0; k < 3; ++k)
  {
    std::vector<double> unit(unknowns, 0.0), column;
    unit[scenes + k] = 1.0;
    if(solve(ata, unit, column))
      *errors[k] = std::sqrt(std::max(0.0, variance * column[scenes + k]));
  }
  return fit;
}

std::vector<CalibrationSample> calibrationSamples(const std::vector<json>& records, bool ao,
                                                  std::vector<std::string>& scenes)
{
  const std::string              per = ao ? "_per_ao_ray" : "_per_primary_ray", kind = ao ? "ao" : "primary";
  std::vector<CalibrationSample> samples;
  std::map<std::string, size_t>  sceneIndex;
  scenes.clear();
  for(const json& r : records)
  {
    const double      flatMrays = number(r, kind + "_mrays_flat"), twoMrays = number(r, kind + "_mrays_two_level");
    const std::string scene = r.value("scene", std::string());
    const auto [it, first]  = sceneIndex.emplace(scene, scenes.size());
    if(first)
    {
      scenes.push_back(scene);
      CalibrationSample flat;
      flat.scene         = it->second;
      flat.nodes         = number(r, "flat_nodes" + per);
      flat.triangles     = number(r, "flat_triangles" + per);
      flat.secondsPerRay = flatMrays > 0 ? 1e-6 / flatMrays : std::nan("");
      if(std::isfinite(flat.nodes) && std::isfinite(flat.triangles) && std::isfinite(flat.secondsPerRay))
        samples.push_back(flat);
    }
    CalibrationSample two;
    two.scene         = it->second;
    two.topNodes      = number(r, "two_level_top_nodes" + per);
    two.instances     = number(r, "two_level_instances" + per);
    two.nodes         = number(r, "two_level_nodes" + per);
    two.triangles     = number(r, "two_level_triangles" + per);
    two.secondsPerRay = twoMrays > 0 ? 1e-6 / twoMrays : std::nan("");
    if(std::isfinite(two.topNodes) && std::isfinite(two.instances) && std::isfinite(two.nodes) &&
       std::isfinite(two.triangles) && std::isfinite(two.secondsPerRay))
      samples.push_back(two);
  }
  return samples;
}

std::string calibrate(const std::vector<std::string>& folders)
{
  if(folders.empty())
    throw std::runtime_error("calibrate needs at least one sweep or tune folder");
  std::vector<json> records;
  for(const std::string& folder : folders)
  {
    const std::string path = (std::filesystem::path(folder) / "points.jsonl").string();
    if(!std::filesystem::exists(path))
      throw std::runtime_error(folder + ": no points.jsonl (a sweep's or a tune's folder)");
    for(json& r : readPointLines(path, LastLine::dropIfTruncated).records)
      records.push_back(std::move(r));
  }
  std::string text = "calibrate: " + std::to_string(records.size()) + " points from " + std::to_string(folders.size()) +
                     " folder(s); seconds per ray = base[scene] + node * nodes + " +
                     "instance * instances + triangle * triangles, least squares\n";
  const CostWeights fixed = kDefaultCostWeights;
  char              line[400];
  for(const bool ao : {false, true})
  {
    std::vector<std::string> scenes;
    const CalibrationFit     f = fitCostWeights(calibrationSamples(records, ao, scenes));
    if(!f.solved)
    {
      std::snprintf(line, sizeof(line),
                    "  %-7s %zu samples: no fit (at least scenes + 4 = %zu, with counts that vary apart)\n",
                    ao ? "AO" : "primary", f.samples, scenes.size() + 4);
      text += line;
      continue;
    }
    std::snprintf(line, sizeof(line),
                  "  %-7s %zu samples: R^2 %.3f; node %.3g +- %.2g ns, instance %.3g +- %.2g ns, triangle %.3g +- %.2g "
                  "ns; relative to a node: instance %.2f, triangle %.2f (the fixed model: %.2f, %.2f)\n",
                  ao ? "AO" : "primary", f.samples, f.rSquared, f.node * 1e9, f.nodeError * 1e9, f.instance * 1e9,
                  f.instanceError * 1e9, f.triangle * 1e9, f.triangleError * 1e9,
                  f.node != 0 ? f.instance / f.node : 0.0, f.node != 0 ? f.triangle / f.node : 0.0,
                  fixed.instance / fixed.node, fixed.triangle / fixed.node);
    text += line;
    if(!(f.nodeError < std::fabs(f.node) && f.instanceError < std::fabs(f.instance) &&
         f.triangleError < std::fabs(f.triangle)))
      text += "          (a weight's standard error (+-) is as large as the weight: these points do not tell it "
              "apart from the others; sweep knobs that move the counts apart, or more scenes)\n";
    for(size_t k = 0; k < scenes.size(); ++k)
    {
      std::snprintf(line, sizeof(line), "          base %-24s %.3g ns\n", scenes[k].c_str(), f.base[k] * 1e9);
      text += line;
    }
  }
  return text;
}

}  // namespace clusterlab
