#include "sweep/calibrate.hpp"

#include "sweep/sweep_points.hpp"
#include "sweep/sweep_summary.hpp"
#include "trace/cost_model.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace clusterlab {
namespace {

using nlohmann::json;
constexpr size_t kUnknowns = 4;  // base, node, instance, triangle

std::array<double, kUnknowns> row(const CalibrationSample& s)
{
  return {1.0, s.topNodes + s.nodes, s.instances, s.triangles};
}

// Solves a * x = b by Gaussian elimination with partial pivoting; false
// when a pivot is (relatively) zero.
bool solve(std::array<std::array<double, kUnknowns>, kUnknowns> a, std::array<double, kUnknowns> b,
           std::array<double, kUnknowns>& x)
{
  double scale = 0;
  for(const auto& r : a)
    for(double v : r)
      scale = std::max(scale, std::fabs(v));
  for(size_t c = 0; c < kUnknowns; ++c)
  {
    size_t pivot = c;
    for(size_t r = c + 1; r < kUnknowns; ++r)
      if(std::fabs(a[r][c]) > std::fabs(a[pivot][c]))
        pivot = r;
    if(!(std::fabs(a[pivot][c]) > 1e-12 * scale))
      return false;
    std::swap(a[c], a[pivot]);
    std::swap(b[c], b[pivot]);
    for(size_t r = c + 1; r < kUnknowns; ++r)
    {
      const double f = a[r][c] / a[c][c];
      for(size_t k = c; k < kUnknowns; ++k)
        a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for(size_t c = kUnknowns; c-- > 0;)
  {
    double v = b[c];
    for(size_t k = c + 1; k < kUnknowns; ++k)
      v -= a[c][k] * x[k];
    x[c] = v / a[c][c];
  }
  return true;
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
  fit.samples = samples.size();
  if(samples.size() < kUnknowns + 1)
    return fit;
  std::array<std::array<double, kUnknowns>, kUnknowns> ata{};
  std::array<double, kUnknowns>                        atb{}, x{};
  for(const CalibrationSample& s : samples)
  {
    const auto r = row(s);
    for(size_t i = 0; i < kUnknowns; ++i)
    {
      atb[i] += r[i] * s.secondsPerRay;
      for(size_t j = 0; j < kUnknowns; ++j)
        ata[i][j] += r[i] * r[j];
    }
  }
  if(!solve(ata, atb, x))
    return fit;
  fit.solved = true;
  fit.base = x[0], fit.node = x[1], fit.instance = x[2], fit.triangle = x[3];
  double mean = 0;
  for(const CalibrationSample& s : samples)
    mean += s.secondsPerRay / double(samples.size());
  double residual = 0, total = 0;
  for(const CalibrationSample& s : samples)
  {
    const auto   r         = row(s);
    const double predicted = x[0] * r[0] + x[1] * r[1] + x[2] * r[2] + x[3] * r[3];
    residual += (s.secondsPerRay - predicted) * (s.secondsPerRay - predicted);
    total += (s.secondsPerRay - mean) * (s.secondsPerRay - mean);
  }
  fit.rSquared = total > 0 ? 1.0 - residual / total : 0.0;
  return fit;
}

std::vector<CalibrationSample> calibrationSamples(const std::vector<json>& records, bool ao)
{
  const std::string              per = ao ? "_per_ao_ray" : "_per_primary_ray", kind = ao ? "ao" : "primary";
  std::vector<CalibrationSample> samples;
  std::set<std::string>          flatSeen;
  for(const json& r : records)
  {
    const double      flatMrays = number(r, kind + "_mrays_flat"), twoMrays = number(r, kind + "_mrays_two_level");
    const std::string scene = r.value("scene", std::string());
    if(flatSeen.insert(scene).second && flatMrays > 0)
    {
      CalibrationSample flat;
      flat.nodes         = number(r, "flat_nodes" + per);
      flat.triangles     = number(r, "flat_triangles" + per);
      flat.secondsPerRay = 1e-6 / flatMrays;
      if(std::isfinite(flat.nodes) && std::isfinite(flat.triangles))
        samples.push_back(flat);
    }
    CalibrationSample two;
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
                     " folder(s); seconds per ray = base + node * nodes + " +
                     "instance * instances + triangle * triangles, least squares\n";
  const CostWeights fixed = kDefaultCostWeights;
  char              line[400];
  for(const bool ao : {false, true})
  {
    const CalibrationFit f = fitCostWeights(calibrationSamples(records, ao));
    if(!f.solved)
    {
      std::snprintf(line, sizeof(line), "  %-7s %zu samples: no fit (at least 5, with counts that vary apart)\n",
                    ao ? "AO" : "primary", f.samples);
      text += line;
      continue;
    }
    std::snprintf(line, sizeof(line),
                  "  %-7s %zu samples: R^2 %.3f; base %.3g ns, node %.3g ns, instance %.3g ns, triangle %.3g ns; "
                  "relative to a node: instance %.2f, triangle %.2f (the fixed model: %.2f, %.2f)\n",
                  ao ? "AO" : "primary", f.samples, f.rSquared, f.base * 1e9, f.node * 1e9, f.instance * 1e9,
                  f.triangle * 1e9, f.node != 0 ? f.instance / f.node : 0.0, f.node != 0 ? f.triangle / f.node : 0.0,
                  fixed.instance / fixed.node, fixed.triangle / fixed.node);
    text += line;
  }
  return text;
}

}  // namespace clusterlab
