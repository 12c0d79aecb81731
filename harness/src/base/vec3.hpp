// A point or direction in 3D, and the few vector operations the cameras and
// rays need.
#pragma once

#include <array>
#include <cmath>

namespace clusterlab {

using Vec3 = std::array<float, 3>;

inline float dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Of unit length; +z for the zero vector.
inline Vec3 normalize(Vec3 v)
{
  const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return length > 0 ? Vec3{v[0] / length, v[1] / length, v[2] / length} : Vec3{0, 0, 1};
}

}  // namespace clusterlab
