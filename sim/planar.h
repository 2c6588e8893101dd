#pragma once

// Small planar vector helpers (x right, y up, angles counter-clockwise).

#include <array>
#include <cmath>

namespace hydestoc::planar {

using Vec2 = std::array<double, 2>;

/// `v` rotated by `theta`.
inline Vec2 rotate(double theta, const Vec2& v) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

/// The z component of a x b.
inline double cross(const Vec2& a, const Vec2& b) {
  return a[0] * b[1] - a[1] * b[0];
}

/// omega x r for a rotation rate omega about z.
inline Vec2 spin(double omega, const Vec2& r) {
  return {-omega * r[1], omega * r[0]};
}

inline Vec2 operator+(const Vec2& a, const Vec2& b) {
  return {a[0] + b[0], a[1] + b[1]};
}
inline Vec2 operator-(const Vec2& a, const Vec2& b) {
  return {a[0] - b[0], a[1] - b[1]};
}
inline Vec2 operator*(double k, const Vec2& a) {
  return {k * a[0], k * a[1]};
}

}  // namespace hydestoc::planar
