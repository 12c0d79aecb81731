#include "sweep/calibrate.hpp"

#include "base/least_squares.hpp"
#include "base/rank_correlation.hpp"
#include "records/sweep_points.hpp"
#include "sweep/sweep_summary.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <system_error>

namespace clusterlab {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The counts as the three weighed columns: boxes entered (top level and
// bottom), instances entered, triangles tested.
std::array<double, 3> columns(const TimedStructure& s)
{
  return {s.topNodes + s.nodes, s.instances, s.triangles};
}

double median(std::vector<double> v)
{
  if(v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return (v[(n - 1) / 2] + v[n / 2]) / 2;
}

double modelledNs(const TimedStructure& s, const CostWeights& w)
{
  return w.ray + w.node * (s.topNodes + s.nodes) + w.instance * s.instances + w.triangle * s.triangles;
}

double medianError(const std::vector<CalibrationPoint>& points, size_t scene, const CostWeights& w)
{
  std::vector<double> errors;
  for(const CalibrationPoint& p : points)
    if(p.scene == scene)
      errors.push_back(std::fabs(predictedRatio(p, w) - measuredRatio(p)) / measuredRatio(p));
  return median(errors);
}

double number(const json& record, const std::string& key)
{
  const double v = metricOf(record, key);
  return std::isfinite(v) ? v : std::nan("");
}

// Finite counts and a time per ray a CPU can take: from a picosecond to a
// second (a record of 1e-300 Mrays/s is damage, not a measurement).
bool plausible(const TimedStructure& s)
{
  return std::isfinite(s.topNodes) && std::isfinite(s.instances) && std::isfinite(s.nodes) &&
         std::isfinite(s.triangles) && s.secondsPerRay >= 1e-12 && s.secondsPerRay <= 1.0;
}

}  // namespace

double predictedRatio(const CalibrationPoint& p, const CostWeights& w)
{
  const double flat = modelledNs(p.flat, w);
  return flat > 0 ? modelledNs(p.twoLevel, w) / flat : std::nan("");
}

double measuredRatio(const CalibrationPoint& p)
{
  return p.twoLevel.secondsPerRay / p.flat.secondsPerRay;
}

CostFit fitCostModel(const std::vector<CalibrationPoint>& points)
{
  CostFit fit;
  fit.points = points.size();
  if(points.size() < 4)
    return fit;
  std::array<double, 3> w{0, 0, 0};  // in units of the base
  NonNegativeFit        f;
  for(int pass = 0; pass < 3; ++pass)
  {
    Matrix              a;
    std::vector<double> y;
    for(const CalibrationPoint& p : points)
    {
      const double                r    = measuredRatio(p);
      const std::array<double, 3> flat = columns(p.flat), two = columns(p.twoLevel);
      const double                scale = 1.0 / (r * (1.0 + w[0] * flat[0] + w[1] * flat[1] + w[2] * flat[2]));
      a.push_back({(r * flat[0] - two[0]) * scale, (r * flat[1] - two[1]) * scale, (r * flat[2] - two[2]) * scale});
      y.push_back((1.0 - r) * scale);
    }
    f = nonNegativeLeastSquares(a, y);
    if(!f.solved)
      return fit;
    w = {f.x[0], f.x[1], f.x[2]};
  }
  // The base in nanoseconds: what each point's flat time says it is.
  std::vector<double> bases;
  for(const CalibrationPoint& p : points)
  {
    const std::array<double, 3> flat = columns(p.flat);
    bases.push_back(p.flat.secondsPerRay * 1e9 / (1.0 + w[0] * flat[0] + w[1] * flat[1] + w[2] * flat[2]));
  }
  const double base = median(bases);
  fit.solved        = true;
  fit.weights       = {base, w[0] * base, w[1] * base, w[2] * base};
  fit.errors        = {0.0, f.errors[0] * base, f.errors[1] * base, f.errors[2] * base};
  fit.nodeHeld = f.atZero[0], fit.instanceHeld = f.atZero[1], fit.triangleHeld = f.atZero[2];
  double mean = 0;
  for(const CalibrationPoint& p : points)
    mean += measuredRatio(p) / double(points.size());
  double residual = 0, total = 0;
  for(const CalibrationPoint& p : points)
  {
    const double r = measuredRatio(p), e = predictedRatio(p, fit.weights) - r;
    residual += e * e;
    total += (r - mean) * (r - mean);
  }
  fit.rSquared = total > 0 ? 1.0 - residual / total : 0.0;
  // A fit the arithmetic could not carry (overflowing counts) is no fit.
  for(const double v : {fit.weights.ray, fit.weights.node, fit.weights.instance, fit.weights.triangle, fit.rSquared})
    if(!std::isfinite(v))
    {
      CostFit none;
      none.points = points.size();
      return none;
    }
  return fit;
}

std::vector<SceneCheck> checkScenes(const std::vector<CalibrationPoint>& points, size_t scenes,
                                    const CostWeights& fixed)
{
  std::vector<SceneCheck> checks(scenes);
  const CostFit           all = fitCostModel(points);
  for(size_t k = 0; k < scenes; ++k)
  {
    SceneCheck&                   c = checks[k];
    std::vector<CalibrationPoint> others;
    std::vector<double>           modelled, measured;
    for(const CalibrationPoint& p : points)
      if(p.scene != k)
        others.push_back(p);
      else
      {
        ++c.points;
        modelled.push_back(predictedRatio(p, fixed));
        measured.push_back(measuredRatio(p));
      }
    const CostFit leftOut = fitCostModel(others);
    c.fixedError          = medianError(points, k, fixed);
    c.fittedError         = all.solved ? medianError(points, k, all.weights) : std::nan("");
    c.leftOutError        = leftOut.solved ? medianError(points, k, leftOut.weights) : std::nan("");
    c.fixedRho            = spearman(modelled, measured).value_or(std::nan(""));
  }
  return checks;
}

std::vector<CalibrationPoint> calibrationPoints(const std::vector<json>& records, bool ao,
                                                std::vector<std::string>& scenes)
{
  const std::string             per = ao ? "_per_ao_ray" : "_per_primary_ray", kind = ao ? "ao" : "primary";
  std::vector<CalibrationPoint> points;
  std::map<std::string, size_t> sceneIndex;
  scenes.clear();
  for(const json& r : records)
  {
    const double     flatMrays = number(r, kind + "_mrays_flat"), twoMrays = number(r, kind + "_mrays_two_level");
    CalibrationPoint p;
    p.flat.nodes             = number(r, "flat_nodes" + per);
    p.flat.triangles         = number(r, "flat_triangles" + per);
    p.flat.secondsPerRay     = flatMrays > 0 ? 1e-6 / flatMrays : std::nan("");
    p.twoLevel.topNodes      = number(r, "two_level_top_nodes" + per);
    p.twoLevel.instances     = number(r, "two_level_instances" + per);
    p.twoLevel.nodes         = number(r, "two_level_nodes" + per);
    p.twoLevel.triangles     = number(r, "two_level_triangles" + per);
    p.twoLevel.secondsPerRay = twoMrays > 0 ? 1e-6 / twoMrays : std::nan("");
    if(!plausible(p.flat) || !plausible(p.twoLevel))
      continue;
    const std::string scene = r.value("scene", std::string());
    const auto [it, first]  = sceneIndex.emplace(scene, scenes.size());
    if(first)
      scenes.push_back(scene);
    p.scene = it->second;
    points.push_back(p);
  }
  return points;
}

namespace {

std::string percent(double v)
{
  char text[32];
  std::snprintf(text, sizeof(text), std::isfinite(v) ? "%.1f%%" : "-", v * 100);
  return text;
}

std::string weight(double value, double error, bool held)
{
  char text[64];
  if(held)
    std::snprintf(text, sizeof(text), "0 (held)");
  else
    std::snprintf(text, sizeof(text), "%.3g +- %.2g", value, error);
  return text;
}

}  // namespace

std::string calibrate(const std::vector<std::string>& folders)
{
  if(folders.empty())
    throw std::runtime_error("calibrate needs at least one sweep or tune folder");
  // Each folder once, each point once: a folder given twice (or a copy of
  // one) would count its points twice and narrow the errors for nothing.
  std::vector<json>                  records;
  std::map<std::string, std::string> seenFolders, seenPoints;
  for(const std::string& folder : folders)
  {
    const fs::path  path = fs::path(folder) / "points.jsonl";
    std::error_code error;
    if(!fs::is_regular_file(path, error))
      throw std::runtime_error(folder + ": no points.jsonl (a sweep's or a tune's folder)");
    const std::string real = fs::weakly_canonical(fs::path(folder), error).string();
    if(error)
      throw std::runtime_error(folder + ": cannot resolve the folder's path (" + error.message() + ")");
    if(const auto [it, fresh] = seenFolders.emplace(real, folder); !fresh)
      throw std::runtime_error(folder + " is given twice (also as " + it->second + "): its points would count twice");
    // Every line whole: a damaged line is refused, not dropped unseen.
    for(json& r : readPointLines(path.string(), LastLine::mustBeWhole).records)
    {
      const std::string text = r.dump();
      if(const auto [it, fresh] = seenPoints.emplace(text, folder); !fresh)
        throw std::runtime_error(folder + " holds a point that " + it->second +
                                 " holds too (the same record): a copy of a folder counts its points twice");
      records.push_back(std::move(r));
    }
  }
  std::string text = "calibrate: " + std::to_string(records.size()) + " points from " + std::to_string(folders.size()) +
                     " folder(s)\n  cost per ray = base + node * nodes + instance * instances + triangle * "
                     "triangles; two-level cost / flat cost fitted to the measured time ratios, non-negative least "
                     "squares\n";
  char line[512];
  for(const bool ao : {false, true})
  {
    const char*                         kind  = ao ? "AO" : "primary";
    const CostWeights                   fixed = ao ? kAoCostWeights : kPrimaryCostWeights;
    std::vector<std::string>            scenes;
    const std::vector<CalibrationPoint> points = calibrationPoints(records, ao, scenes);
    const CostFit                       f      = fitCostModel(points);
    if(!f.solved)
    {
      std::snprintf(
          line, sizeof(line),
          "  %-7s %zu points: no fit (it needs at least 4 points of plausible times, whose counts vary apart)\n", kind,
          f.points);
      text += line;
      continue;
    }
    std::snprintf(line, sizeof(line),
                  "  %-7s %zu points, %zu scenes: R^2 %.3f of the ratios; base %.3g ns, node %s ns, instance %s ns, "
                  "triangle %s ns\n          the fixed model: base %.3g, node %.3g, instance %.3g, triangle %.3g ns\n",
                  kind, f.points, scenes.size(), f.rSquared, f.weights.ray,
                  weight(f.weights.node, f.errors.node, f.nodeHeld).c_str(),
                  weight(f.weights.instance, f.errors.instance, f.instanceHeld).c_str(),
                  weight(f.weights.triangle, f.errors.triangle, f.triangleHeld).c_str(), fixed.ray, fixed.node,
                  fixed.instance, fixed.triangle);
    text += line;
    if(f.nodeHeld || f.instanceHeld || f.triangleHeld)
      text += "          (held: at 0, where the best fit would take that weight below zero, which no cost is: over "
              "these points its count adds nothing the others do not explain)\n";
    if(!((f.nodeHeld || f.errors.node < f.weights.node) && (f.instanceHeld || f.errors.instance < f.weights.instance) &&
         (f.triangleHeld || f.errors.triangle < f.weights.triangle)))
      text += "          (a weight's standard error (+-) is as large as the weight: these points do not tell it "
              "apart from the others; sweep knobs that move the counts apart, or more scenes)\n";
    std::snprintf(line, sizeof(line), "          %-24s %6s  %-34s %s\n", "scene", "points",
                  "ratio error: fixed / fitted / left out", "rho fixed");
    text += line;
    const std::vector<SceneCheck> checks = checkScenes(points, scenes.size(), fixed);
    for(size_t k = 0; k < scenes.size(); ++k)
    {
      const SceneCheck& c = checks[k];
      const std::string errors =
          percent(c.fixedError) + " / " + percent(c.fittedError) + " / " + percent(c.leftOutError);
      char rho[16];
      std::snprintf(rho, sizeof(rho), std::isfinite(c.fixedRho) ? "%+.2f" : "-", c.fixedRho);
      std::snprintf(line, sizeof(line), "          %-24s %6zu  %-34s %s\n", scenes[k].c_str(), c.points, errors.c_str(),
                    rho);
      text += line;
    }
    size_t worst = 0;
    for(size_t k = 1; k < checks.size(); ++k)
      if(!(checks[k].leftOutError <= checks[worst].leftOutError))
        worst = k;
    if(!checks.empty() && std::isfinite(checks[worst].leftOutError))
    {
      std::snprintf(line, sizeof(line), "          left out, the worst predicted scene: %s, %s median ratio error\n",
                    scenes[worst].c_str(), percent(checks[worst].leftOutError).c_str());
      text += line;
    }
  }
  return text;
}

}  // namespace clusterlab
