// Colour maths for the images, as pure functions.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace clusterlab {

using Rgb = std::array<float, 3>;

// viridis (van der Walt and Smith, matplotlib's default map since 2.0,
// released under CC0): its lightness rises steadily from dark violet to
// yellow, so the order of values reads the same in greyscale and to a
// colour-blind reader, and the sweep and tune plots use it too. These are
// its 33 colours at t = k / 32, sRGB, sampled from matplotlib 3.6's table;
// between them the map is linear, within 3 of 255 of the full table.
inline Rgb heatColour(float t)
{
  static constexpr int kSegments = 32;
  static constexpr Rgb kViridis[kSegments + 1]{
      {0.2670f, 0.0049f, 0.3294f}, {0.2770f, 0.0503f, 0.3757f}, {0.2823f, 0.0950f, 0.4173f},
      {0.2829f, 0.1359f, 0.4534f}, {0.2788f, 0.1755f, 0.4834f}, {0.2706f, 0.2141f, 0.5071f},
      {0.2590f, 0.2515f, 0.5247f}, {0.2450f, 0.2877f, 0.5373f}, {0.2297f, 0.3224f, 0.5457f},
      {0.2143f, 0.3556f, 0.5512f}, {0.1994f, 0.3876f, 0.5546f}, {0.1856f, 0.4186f, 0.5568f},
      {0.1727f, 0.4488f, 0.5579f}, {0.1607f, 0.4785f, 0.5581f}, {0.1490f, 0.5081f, 0.5573f},
      {0.1378f, 0.5375f, 0.5549f}, {0.1276f, 0.5669f, 0.5506f}, {0.1206f, 0.5964f, 0.5436f},
      {0.1206f, 0.6258f, 0.5335f}, {0.1323f, 0.6550f, 0.5197f}, {0.1579f, 0.6838f, 0.5017f},
      {0.1966f, 0.7118f, 0.4792f}, {0.2461f, 0.7389f, 0.4520f}, {0.3041f, 0.7647f, 0.4199f},
      {0.3692f, 0.7889f, 0.3829f}, {0.4401f, 0.8111f, 0.3410f}, {0.5160f, 0.8312f, 0.2943f},
      {0.5958f, 0.8487f, 0.2433f}, {0.6785f, 0.8637f, 0.1895f}, {0.7624f, 0.8764f, 0.1371f},
      {0.8456f, 0.8873f, 0.0997f}, {0.9261f, 0.8973f, 0.1041f}, {0.9932f, 0.9062f, 0.1439f}};
  t             = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * float(kSegments);
  const int   i = std::min(kSegments - 1, int(t));
  const float f = t - float(i);
  const Rgb&  a = kViridis[i];
  const Rgb&  b = kViridis[i + 1];
  return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
}

// CIE L* (0 black .. 100 white) of an sRGB colour: the lightness a reader
// sees, for the colour map's test.
inline float cieLightness(const Rgb& c)
{
  const auto  linear = [](float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); };
  const float y      = 0.2126f * linear(c[0]) + 0.7152f * linear(c[1]) + 0.0722f * linear(c[2]);
  const float f      = y > 216.0f / 24389.0f ? std::cbrt(y) : (24389.0f / 27.0f * y + 16.0f) / 116.0f;
  return 116.0f * f - 16.0f;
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
