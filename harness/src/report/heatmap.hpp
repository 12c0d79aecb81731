// Colour maths for the images, as pure functions.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace clusterlab {

using Rgb = std::array<float, 3>;

// A perceptually ordered map from dark blue through green to yellow and red,
// piecewise linear between seven stops, for t in [0, 1].
inline Rgb heatColour(float t)
{
  static constexpr Rgb kStops[7]{{0.05f, 0.03f, 0.25f}, {0.15f, 0.25f, 0.75f}, {0.10f, 0.60f, 0.85f},
                                 {0.20f, 0.80f, 0.45f}, {0.85f, 0.85f, 0.15f}, {0.95f, 0.45f, 0.10f},
                                 {0.70f, 0.05f, 0.05f}};
  t             = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * 6.0f;
  const int   i = std::min(5, int(t));
  const float f = t - float(i);
  return {kStops[i][0] + f * (kStops[i + 1][0] - kStops[i][0]), kStops[i][1] + f * (kStops[i + 1][1] - kStops[i][1]),
          kStops[i][2] + f * (kStops[i + 1][2] - kStops[i][2])};
}

// A distinct, saturated colour per cluster id (golden-ratio hues).
inline Rgb clusterColour(uint32_t cluster)
{
  const float h = std::fmod(float(cluster) * 0.61803398875f, 1.0f) * 6.0f;
  const float s = 0.55f + 0.35f * float((cluster * 2654435761u) >> 31), v = 0.95f;
  const int   i = int(h) % 6;
  const float f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), r = v * (1 - s * (1 - f));
  switch(i)
  {
  case 0:
    return {v, r, p};
  case 1:
    return {q, v, p};
  case 2:
    return {p, v, r};
  case 3:
    return {p, q, v};
  case 4:
    return {r, p, v};
  default:
    return {v, p, q};
  }
}

}  // namespace clusterlab
